"""Realtime: match time at the wall clock's pace, as in Gazebo. The
course-style example against every built-in policy and against itself."""

import pytest


@pytest.mark.parametrize("opponent", ["none", "optimal", "seed", "sweeper", "rammer", "script"])
def test_the_example_plays_in_real_time(example, match, opponent):
    # Its first block is placed about 10 s into the match.
    m = match(red=example, blue=example if opponent == "script" else opponent, duration=13,
              clock="realtime")
    red = m.team("red")["script"]
    assert red["exit"] == "exit 0" and red["failure"] == "" and red["commands"] > 0
    assert m.result["wall_time_s"] >= 13.0, "match time at the wall clock's pace"
    assert m.result["clock"] == "realtime" and "realtime_max_late_ms" in m.result
    if opponent not in ("sweeper", "rammer"):  # those two may keep it from its goal
        assert m.team("red")["score"] >= 2
        assert "stacked: 1 high" in m.log()


def test_before_the_start_in_real_time_there_is_no_state(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        before = lynx.get_state(), lynx.get_object_state()[0], rospy.get_time()
        lynx.wait_for_start()
        after = lynx.get_state()
        record(dict(before=before, after=after))
    """)
    r = match(red=script, duration=1, clock="realtime").measured()
    assert r["before"] == [[[], []], [], 0.0]
    assert len(r["after"][0]) == 6
