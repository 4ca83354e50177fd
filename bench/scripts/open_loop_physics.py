#!/usr/bin/env python3
"""How much of a match's wall time is the physics of its moving arms.

For each seed: a match of `optimal` against `seed` with a replay; the same
seed again with both arms commanded, open loop, the set-points the replay
recorded (its frames' "arms"), no controller running; and once more with
both arms idle on their start set-points, in the same Python loop. The
first minus the second is what the controllers cost; the second over the
third is what moving arms, held blocks and contacts cost the simulator.

    PYTHONPATH=build/python /usr/bin/python3 bench/scripts/open_loop_physics.py [FIRST LAST]

Prints a row per seed and the medians (docs/BENCHMARKS.md, issue 25).
"""
import os
import sys
import tempfile
import time

import numpy as np

import lynxstack


def timed_open_loop(seed, commands):
    start = time.perf_counter()
    sim = lynxstack.Simulator(seed=seed, red="commanded", blue="commanded", record_replay=False)
    k = 0
    while not sim.over:
        sim.step(red=commands["red"][k], blue=commands["blue"][k])
        k += 1
    return time.perf_counter() - start, sim.score()


def main():
    first, last = (int(a) for a in sys.argv[1:3]) if len(sys.argv) >= 3 else (31, 40)
    print("seed  match_s  controllers_s  open_loop_s  idle_s  score(match, open loop)")
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for seed in range(first, last + 1):
            path = os.path.join(d, "m.jsonl")
            m = lynxstack.match(red="optimal", blue="seed", seed=seed, clock="lockstep")
            lynxstack.match(red="optimal", blue="seed", seed=seed, clock="lockstep", replay=path)
            r = lynxstack.read_replay(path)
            # Frame k + 1 holds the set-points that applied over tick k.
            commands = {t: np.column_stack([r["arms"][t]["q_ref"], r["arms"][t]["gripper_ref_mm"]])[1:]
                        for t in ("red", "blue")}
            open_loop_s, score = timed_open_loop(seed, commands)
            rest = np.tile([0, 0, 0, 0, 0, 30.0], (len(commands["red"]), 1))
            idle_s, _ = timed_open_loop(seed, {"red": rest, "blue": rest})
            controllers_s = (m["red"]["controller"]["total_ms"] + m["blue"]["controller"]["total_ms"]) / 1e3
            rows.append((m["wall_time_s"], controllers_s, open_loop_s, idle_s))
            print(f"{seed:4d}  {m['wall_time_s']:7.3f}  {controllers_s:13.3f}  {open_loop_s:11.3f}  "
                  f"{idle_s:6.3f}  {m['red']['score']}, {score['red']['score']}", flush=True)
    med = np.median(np.array(rows), axis=0)
    print(f"median: match {med[0]:.3f} s, controllers {med[1]:.3f} s, open loop {med[2]:.3f} s, "
          f"idle {med[3]:.3f} s; open loop / idle {np.median([r[2] / r[3] for r in rows]):.2f}, "
          f"match / idle {np.median([r[0] / r[3] for r in rows]):.2f}")


if __name__ == "__main__":
    main()
