"""Runs a team script under lynxstack: python3 lynxstack_launch.py SCRIPT COLOR.

As `cd <folder>; python3 SCRIPT COLOR` would, with lynxstack's stand-ins for
arm_controller and rospy first on the path (ahead of any copy the script's
folder or its sys.path.append of the course's Core folder would find) and,
in lockstep, time.sleep, time.time and time.monotonic on the match clock
(in realtime only time.sleep is replaced, by one that ends with the match).
"""

import os
import runpy
import sys
import traceback

standins = os.path.dirname(os.path.abspath(__file__))
script, color = os.path.abspath(sys.argv[1]), sys.argv[2]
sys.path[0] = os.path.dirname(script)
sys.path.insert(0, standins)

import _lynxstack_channel as channel  # noqa: E402

channel.connect(color)
channel.patch_time()
sys.argv = [script, color]
try:
    runpy.run_path(script, run_name="__main__")
except SystemExit:
    raise
except BaseException as e:
    # The script's own frames only: not this launcher's nor runpy's.
    tb = e.__traceback__
    while tb is not None and tb.tb_frame.f_code.co_filename != script:
        tb = tb.tb_next
    traceback.print_exception(type(e), e, tb or e.__traceback__)
    channel.report_error(traceback.format_exception_only(type(e), e)[-1].strip())
    sys.exit(1)
