"""Bad scripts are clean results: the match goes on and ends on time, the
bad script's arm holds, lynxstack exits 0 with the failure in its result,
and it never waits on a script beyond --script-timeout of wall time."""

import stat

# Blue watches red's arm through get_opponent_state() and records it.
WATCHER = """
    import sys
    import rospy
    from arm_controller import ArmController
    lynx = ArmController(sys.argv[1])
    lynx.wait_for_start()
    seen = {}
    for t in (1.0, 1.5, 2.5):
        rospy.sleep(t - rospy.get_time())
        seen[str(t)] = lynx.get_opponent_state()[0]
    record(seen, "watched.json")
"""


def bad(write_script, match, body, duration=3, blue="none", extra=()):
    red = write_script(body)
    return match(red=red, blue=blue, duration=duration,
                 extra=["--script-timeout", "1"] + list(extra))


def assert_holds(m, moved_to=0.5):
    seen = m.measured("watched.json")
    assert abs(seen["1.5"][0] - moved_to) < 0.03
    assert abs(seen["2.5"][0] - seen["1.5"][0]) < 0.005, "the arm holds its set-point"


def test_raises_at_import(write_script, match):
    m = bad(write_script, match, "raise ValueError('bad at import')")
    s = m.team("red")["script"]
    assert s["exit"] == "exit 1" and s["error"] == "ValueError: bad at import"
    assert "Traceback" in m.log() and "lynxstack_launch" not in m.log()


def test_raises_later_and_its_arm_holds(write_script, match, tmp_path):
    blue = write_script(WATCHER, name="watcher.py", folder=tmp_path / "blue")
    m = bad(write_script, match, """
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        lynx.set_pos([0.5, 0, 0, 0, 0, 30])
        rospy.sleep(1.2)
        {}["missing"]
    """, blue=blue)
    s = m.team("red")["script"]
    assert s["exit"] == "exit 1" and s["error"] == "KeyError: 'missing'"
    assert abs(s["ended_s"] - 1.2) < 1e-9
    m.folder = str(tmp_path / "blue")
    assert_holds(m)


def test_exits_early(write_script, match):
    m = bad(write_script, match, """
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        rospy.sleep(0.5)
        sys.exit(3)
    """)
    s = m.team("red")["script"]
    assert s["exit"] == "exit 3" and s["error"] == "" and s["failure"] == ""
    assert abs(s["ended_s"] - 0.5) < 1e-9


def test_hangs_and_is_stopped(write_script, match, tmp_path):
    blue = write_script(WATCHER, name="watcher.py", folder=tmp_path / "blue")
    m = bad(write_script, match, """
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        lynx.set_pos([0.5, 0, 0, 0, 0, 30])
        rospy.sleep(1.2)
        while True:
            pass
    """, blue=blue)
    s = m.team("red")["script"]
    assert "hung" in s["failure"] and "t = 1.20 s" in s["failure"]
    assert s["exit"] == "signal SIGTERM", "stopped when found hung"
    assert m.result["wall_time_s"] < 1.0 + 5.0, "waited one --script-timeout, not more"
    m.folder = str(tmp_path / "blue")
    assert_holds(m)


def test_ignores_sigterm_and_is_killed(write_script, match):
    m = bad(write_script, match, """
        import signal, sys
        from arm_controller import ArmController
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        while True:
            pass
    """)
    assert m.team("red")["script"]["exit"] == "signal SIGKILL"


def test_never_connects(write_script, match, tmp_path):
    # An "interpreter" that never runs the launcher.
    fake = tmp_path / "fake_python"
    fake.write_text("#!/bin/sh\nexec sleep 100\n")
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    red = write_script("pass")
    m = match(red=red, duration=2, extra=["--script-timeout", "1"], python=str(fake))
    s = m.team("red")["script"]
    assert "did not connect within 1.0 s" in s["failure"]
    assert s["exit"] == "signal SIGTERM" and s["commands"] == 0
    assert m.result["wall_time_s"] < 6.0


def test_malformed_and_non_finite_requests(write_script, match):
    m = bad(write_script, match, """
        import math, sys
        import rospy
        import _lynxstack_channel as channel
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        lynx.command([0.3, 0, 0, 0, 0, 30])
        rospy.sleep(0.5)
        lynx.command([math.nan, 0, 0, 0, 0, 30])
        rospy.sleep(0.1)
        lynx.set_pos([0, math.inf, 0, 0, 0, 30])
        replies = []
        for raw in (b"not json\\n", b'{"op": "command", "q": [1, 2]}\\n',
                    b'{"op": "fly"}\\n', b"x" * 10000 + b"\\n"):
            channel._sock.sendall(raw)
            replies.append(channel._reader.readline().decode())
        rospy.sleep(1.0)
        record(dict(replies=replies, q=lynx.get_state()[0]))
    """)
    red = m.team("red")
    s = red["script"]
    assert s["malformed"] == 4 and s["failure"] == "" and s["exit"] == "exit 0"
    assert red["commands_held"]["non_finite"] == 2
    r = m.measured()
    assert all('"ok":false' in reply and "malformed request" in reply for reply in r["replies"])
    assert abs(r["q"][0] - 0.3) < 0.02, "the arm kept its last good set-point"
    log = m.log()
    assert log.count("malformed request") == 4
    assert "command: entry 1 is not finite; the command guard holds the arm" in log
    assert "set_pos: entry 2 is not finite" in log


def test_floods_the_channel(write_script, match):
    # Requests as fast as it can, reading every reply: at most 64 a tick.
    m = bad(write_script, match, """
        import sys
        import _lynxstack_channel as channel
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        try:
            while True:
                channel._sock.sendall(b"garbage\\n")
                channel._reader.readline()
        except OSError:  # the match is over: lynxstack closed the channel
            sys.exit(0)
    """, duration=2)
    s = m.team("red")["script"]
    assert s["exit"] == "exit 0" and s["failure"] == ""
    assert abs(s["malformed"] - 64 * 100) <= 64, "64 a tick over 100 ticks"
    assert m.log().count("malformed request") == 20, "the log keeps the first 20"


def test_floods_without_reading(write_script, match):
    m = bad(write_script, match, """
        import sys
        import _lynxstack_channel as channel
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        while True:
            channel._sock.sendall(b'{"op": "time"}\\n' * 1000)
    """, duration=2)
    s = m.team("red")["script"]
    assert "stopped reading" in s["failure"] or "hung" in s["failure"]
    assert m.result["wall_time_s"] < 8.0


def test_a_loop_without_sleep_runs_once_a_tick(write_script, match):
    m = bad(write_script, match, """
        import sys
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        while True:
            q, _ = lynx.get_state()
            lynx.command([0.2, 0, 0, 0, 0, 30])
    """, duration=2)
    s = m.team("red")["script"]
    assert s["exit"] == "exit 0" and abs(s["commands"] - 100) <= 1


def test_connects_twice(write_script, match):
    m = bad(write_script, match, """
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        try:
            ArmController(sys.argv[1])
        except RuntimeError as e:
            print("second:", e)
        lynx.wait_for_start()
        lynx.set_pos([0.3, 0, 0, 0, 0, 30])
        rospy.sleep(1.5)
        record(lynx.get_state()[0])
        ArmController("blue")
    """)
    s = m.team("red")["script"]
    assert "second: lynxstack: an ArmController for red exists already" in m.log()
    assert abs(m.measured()[0] - 0.3) < 0.02, "the first one still drives the arm"
    assert s["exit"] == "exit 1" and "RuntimeError" in s["error"]
