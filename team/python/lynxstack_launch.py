"""Runs a team script under lynxstack: python3 lynxstack_launch.py SCRIPT COLOR.

As `cd <folder>; python3 SCRIPT COLOR` would, with lynxstack's stand-ins for
arm_controller and rospy first on the path (ahead of any copy the script's
folder or its sys.path.append of the course's Core folder would find) and,
in lockstep, time.sleep, time.time and time.monotonic on the match clock
(in realtime only time.sleep is replaced, by one that ends with the match).
With LYNXSTACK_COMPAT=2020 (--compat 2020) the team's own modules are read
as Python 2.7 and numpy behaves as 1.13 (_lynxstack_compat).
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
import _lynxstack_compat as compat  # noqa: E402

COMPAT_2020 = os.environ.get("LYNXSTACK_COMPAT") == "2020"

channel.connect(color)
channel.patch_time()
sys.argv = [script, color]
try:
    if COMPAT_2020:
        compat.install(script, standins,
                       on_ragged=lambda n: setattr(channel, "ragged_arrays", n))
        compat.run_main(script)
    else:
        runpy.run_path(script, run_name="__main__")
    channel.flush_counts()
except SystemExit:
    channel.flush_counts()
    raise
except BaseException as e:
    # The script's own frames only: not this launcher's nor runpy's.
    tb = e.__traceback__
    while tb is not None and tb.tb_frame.f_code.co_filename != script:
        tb = tb.tb_next
    if tb is None and not isinstance(e, SyntaxError):  # a SyntaxError says where itself
        tb = e.__traceback__
    traceback.print_exception(type(e), e, tb)
    error = traceback.format_exception_only(type(e), e)[-1].strip()
    channel.report_error(error[:400] + ("" if COMPAT_2020 else compat.hint(e)))
    sys.exit(1)
