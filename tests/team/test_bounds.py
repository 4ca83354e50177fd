"""Bounded scripts: a script's log is capped, every process it starts ends
with its match (a detached one too), its memory is capped; and each match
still ends, with what happened in its result."""

import os

import pytest

# A script that plays (sleeps in match time) while it does something else.
PLAYS = """
    import sys
    import rospy
    from arm_controller import ArmController
    lynx = ArmController(sys.argv[1])
    lynx.wait_for_start()
"""


@pytest.mark.parametrize("clock", ["lockstep", "realtime"])
def test_a_flooding_script_s_log_stays_under_its_cap(write_script, match, clock):
    script = write_script(PLAYS + """
    line = "x" * 999 + "\\n"
    while True:
        sys.stdout.write(line * 1000)  # 1 MB
        rospy.sleep(0.02)
    """)
    m = match(red=script, duration=2, clock=clock, extra=["--script-log-mb", "1"])
    s = m.team("red")["script"]
    assert s["exit"] == "exit 0" and s["failure"] == ""
    size = os.path.getsize(s["log"])
    notes = [line for line in m.log().splitlines() if line.startswith("lynxstack:")]
    assert size <= 1_000_000 + sum(len(n) + 1 for n in notes)
    assert size >= 1_000_000 - 1000, "whole lines, up to the cap"
    assert sum("reached its cap of 1 MB" in n for n in notes) == 1, notes
    # 1 MB a tick for 2 s (lockstep: 100 ticks, 99 MB dropped; realtime: as
    # many as the script managed to write on this machine, beyond the first).
    assert s["log_dropped_bytes"] >= (90_000_000 if clock == "lockstep" else 1000)
    assert s["log_dropped_bytes"] % 1000 == 0, "counted in whole lines"


def test_a_script_under_the_cap_loses_nothing(write_script, match):
    script = write_script(PLAYS + """
    for i in range(2000):
        print("line %d" % i)
    rospy.sleep(0.5)
    """)
    m = match(red=script, duration=1, extra=["--script-log-mb", "1"])
    assert m.team("red")["script"]["log_dropped_bytes"] == 0
    lines = m.log().splitlines()
    assert lines[:2000] == ["line %d" % i for i in range(2000)]


def alive(pid):
    try:
        os.kill(pid, 0)
        with open("/proc/%d/stat" % pid) as f:  # a zombie is not running
            return f.read().split(")")[-1].split()[0] != "Z"
    except (ProcessLookupError, FileNotFoundError):
        return False


DETACHES = """
    import os
    def detach(name):
        # A double fork and setsid: the grandchild is nobody's child but init's.
        if os.fork() == 0:
            os.setsid()
            if os.fork() == 0:
                with open(name, "w") as f:
                    f.write(str(os.getpid()))
                while True:
                    pass
            os._exit(0)
        os.wait()
    detach("grandchild.pid")
    while not os.path.exists("grandchild.pid"):
        pass
"""


@pytest.mark.parametrize("ends", ["with the match", "by itself"])
def test_a_detached_looping_grandchild_ends_with_the_match(write_script, match, tmp_path, ends):
    script = write_script(PLAYS + DETACHES + (
        "    rospy.sleep(30)\n" if ends == "with the match" else "    sys.exit(0)\n"))
    m = match(red=script, duration=2)
    s = m.team("red")["script"]
    assert s["exit"] == "exit 0" and s["failure"] == ""
    pid = int((tmp_path / "grandchild.pid").read_text())
    assert not alive(pid), "gone when lynxstack returns"


def test_a_detached_child_that_ignores_sigterm_and_floods_the_log_is_killed(write_script, match,
                                                                             tmp_path):
    script = write_script(PLAYS + """
    import os, signal
    if os.fork() == 0:
        os.setsid()
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        with open("child.pid", "w") as f:
            f.write(str(os.getpid()))
        while True:
            print("still here")
    while not os.path.exists("child.pid"):
        pass
    rospy.sleep(30)
    """)
    m = match(red=script, duration=1, clock="realtime", extra=["--script-log-mb", "0.01"])
    assert m.team("red")["script"]["exit"] == "exit 0"
    assert not alive(int((tmp_path / "child.pid").read_text()))
    assert m.team("red")["script"]["log_dropped_bytes"] > 0, "10 kB kept, the rest dropped"


def test_a_script_that_allocates_without_end_fails_with_its_cap_named(write_script, match):
    script = write_script(PLAYS + """
    hoard = []
    while True:
        hoard.append(bytearray(10 ** 7))
    """)
    m = match(red=script, duration=2, extra=["--script-memory-mb", "300"])
    s = m.team("red")["script"]
    assert s["exit"] == "exit 1" and s["error"] == "MemoryError", m.log()
    assert s["failure"] == ("it ran out of memory under its cap of 300 MB of address space "
                            "(--script-memory-mb)")
    assert "MemoryError" in m.log()


def test_numpy_scripts_run_under_the_default_memory_cap(write_script, match):
    script = write_script(PLAYS + """
    import numpy as np
    a = np.random.default_rng(1).random((500, 500))
    record(float(np.linalg.det(a @ a.T) != 0))
    rospy.sleep(0.5)
    """)
    m = match(red=script, duration=1)
    assert m.team("red")["script"]["error"] == "" and m.measured() == 1.0


def test_the_caps_refuse_what_makes_no_sense(write_script, match):
    script = write_script(PLAYS)
    for flag, value in (("--script-memory-mb", "100"), ("--script-log-mb", "-1")):
        m = match(red=script, duration=1, extra=[flag, value], check=False)
        assert m.proc.returncode != 0 and flag in m.proc.stderr, m.proc.stderr


def test_a_script_that_stops_its_supervisor_still_ends_with_the_match(write_script, match):
    script = write_script(PLAYS + """
    import os, signal
    os.kill(os.getppid(), signal.SIGSTOP)  # the supervisor: it runs as we do
    rospy.sleep(30)
    """)
    m = match(red=script, duration=1)
    s = m.team("red")["script"]
    assert s["exit"] == "unknown (its supervisor was killed)"
    assert "the script's supervisor did not end within 3.5 s of its stop: killed" in m.log()
