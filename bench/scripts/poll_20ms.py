#!/usr/bin/env python3
"""The lockstep benchmark's team script: reads everything, then sleeps 20 ms.

A controller loop as the course's scripts wrote it (state, blocks, the other
arm, a command, time.sleep(0.02)), for `lynxstack bench match --red
script:bench/scripts/poll_20ms.py` (docs/BENCHMARKS.md, "Team scripts").
"""

import math
import sys
import time

from arm_controller import ArmController

lynx = ArmController(sys.argv[1])
lynx.wait_for_start()
t0 = time.time()
while True:
    q, qd = lynx.get_state()
    names, poses, twists = lynx.get_object_state()
    opponent, _ = lynx.get_opponent_state()
    t = time.time() - t0
    lynx.command([0.3 * math.sin(0.5 * t), 0.2, 0.1, 0.3, 0.0, 30.0])
    time.sleep(0.02)
