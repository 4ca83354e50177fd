"""The stand-in ArmController and rospy against the course's semantics.

Each test writes a small team script that measures something from inside a
match and record()s it; the test checks the numbers. Lockstep matches, so
each is repeatable.
"""

import json
import math
import os
import subprocess

import numpy as np
from conftest import BIN

# The course's AL5D (docs/COURSE.md), for checking get_poses independently.
DH = [(0, -math.pi / 2, 76.2, 0), (146.05, 0, 0, -math.pi / 2), (187.325, 0, 0, math.pi / 2),
      (0, -math.pi / 2, 0, -math.pi / 2), (0, 0, 68, 0)]
RED_BASE = np.array([-200.0, -200.0, 0.0])
NAMES = {"cube_static%d" % i for i in range(1, 9)} | {"cube_dynamic%d" % i for i in range(1, 6)}


def frames(q):
    T, out = np.eye(4), [np.eye(4)]
    for (a, alpha, d, offset), qi in zip(DH, q):
        th = qi + offset
        T = T @ np.array([[math.cos(th), -math.sin(th) * math.cos(alpha),
                           math.sin(th) * math.sin(alpha), a * math.cos(th)],
                          [math.sin(th), math.cos(th) * math.cos(alpha),
                           -math.cos(th) * math.sin(alpha), a * math.sin(th)],
                          [0, math.sin(alpha), math.cos(alpha), d], [0, 0, 0, 1]])
        out.append(T)
    return out


def test_state_units_rounding_and_objects(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        rospy.sleep(0.5)
        pos, vel = lynx.get_state()
        opp_pos, opp_vel = lynx.get_opponent_state()
        names, poses, twists = lynx.get_object_state()
        frames = lynx.get_poses()
        record(dict(pos=pos, vel=vel, opp_pos=opp_pos, opp_vel=opp_vel, names=names,
                    poses=[p.tolist() for p in poses], twists=twists,
                    pose_types=sorted({type(p).__name__ for p in poses}),
                    pos_type=type(pos).__name__, frames=[f.tolist() for f in frames],
                    collided=lynx.is_collided()))
    """)
    m = match(red=script, extra=["--sensing", "exact"]).measured()
    assert m["pos_type"] == "list" and len(m["pos"]) == 6 and len(m["vel"]) == 6
    for v in m["pos"] + m["vel"] + m["opp_pos"] + m["opp_vel"]:
        assert round(v, 3) == v, "rounded to 3 decimals as the course did"
    assert all(abs(q) < 0.05 for q in m["pos"][:5]), "the start configuration is q = 0"
    assert 15.0 < m["pos"][5] <= 30.0, "the gripper in the course's mm, open"
    assert len(m["opp_pos"]) == 6, "a 'none' opponent still has a state"
    assert set(m["names"]) == NAMES
    assert m["pose_types"] == ["ndarray"]
    for name, T in zip(m["names"], m["poses"]):
        T = np.array(T)
        assert T.shape == (4, 4) and np.allclose(T[3], [0, 0, 0, 1])
        assert np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3), atol=1e-9)
        z = T[2, 3]  # mm: settled centres at 10 and 30 (platforms), 60 (turntable)
        expected = (10.0, 30.0) if "static" in name else (60.0,)
        assert min(abs(z - e) for e in expected) < 2.0, (name, z)
    # get_poses: DH frames 0..5 in the world, mm, at the measured configuration.
    assert len(m["frames"]) == 6
    for F, G in zip(m["frames"], frames(m["pos"][:5])):
        F = np.array(F)
        assert np.allclose(F[:3, 3], G[:3, 3] + RED_BASE, atol=0.5)  # q rounded to 1e-3
        assert np.allclose(F[:3, :3], G[:3, :3], atol=2e-3)
        assert np.allclose(F, np.round(F, 3))
    assert m["collided"] is False


def test_set_pos_interpolates_in_match_time_and_command_does_not(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        rospy.sleep(0.5)
        def trace(seconds):
            rate, out, t0 = rospy.Rate(50), [], rospy.get_time()
            while rospy.get_time() - t0 < seconds:
                out.append((rospy.get_time(), lynx.get_state()[0][0]))
                rate.sleep()
            return out
        t_set = rospy.get_time()
        lynx.set_pos([0.5, 0, 0, 0, 0, 30])
        interpolated = trace(1.5)
        t_command = rospy.get_time()
        lynx.command([0, 0, 0, 0, 0, 30])
        direct = trace(1.0)
        record(dict(t_set=t_set, interpolated=interpolated, t_command=t_command, direct=direct))
    """)
    m = match(red=script, duration=4).measured()

    def at(trace, t):
        return min(trace, key=lambda s: abs(s[0] - t))[1]

    # max(ceil(80 * 0.5), 2) = 40 way-points, one a tick: 0.5 rad in 39 periods.
    speed = 0.5 / (39 * 0.02)
    t0 = m["t_set"]
    mean_speed = (at(m["interpolated"], t0 + 0.6) - at(m["interpolated"], t0 + 0.2)) / 0.4
    assert abs(mean_speed - speed) < 0.1 * speed, mean_speed
    assert at(m["interpolated"], t0 + 0.1) < 0.1
    assert abs(at(m["interpolated"], t0 + 1.5) - 0.5) < 0.02
    # command(): the set-point at once; the PID alone limits the motion.
    t1 = m["t_command"]
    assert 0.5 - at(m["direct"], t1 + 0.1) > 2 * at(m["interpolated"], t0 + 0.1)
    assert abs(at(m["direct"], t1 + 1.0)) < 0.03


def test_set_pos_clamps_with_a_warning_per_joint(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        lynx.set_pos([2.0, 0.0, 0.0, -2.5, 0.0, 30.0])
        rospy.sleep(3.5)  # 1.9 rad for joint 4: 152 way-points
        record(lynx.get_state()[0])
        try:
            lynx.set_pos([0, 0, 0])
        except ValueError as e:
            print("ValueError:", e)
    """)
    m = match(red=script, duration=4)
    pos = m.measured()
    assert abs(pos[0] - 1.4) < 0.02 and abs(pos[3] + 1.9) < 0.03
    log = m.log()
    assert "WARNING: set_pos: joint 1 is 2, beyond its limit 1.4: clamped" in log
    assert "WARNING: set_pos: joint 4 is -2.5, beyond its limit -1.9: clamped" in log
    assert log.count("WARNING: set_pos") == 2
    assert "ValueError: set_pos: expected 6 values, got 3" in log


def test_set_vel_integrates_and_keeps_inside_the_limits(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        lynx.set_vel([0.3, 0, 0, 0, 0, 0])
        rospy.sleep(1.0)
        lynx.set_vel([0, 0, 0, 0, 0, 0])
        rospy.sleep(0.5)
        after_one_second = lynx.get_state()[0][0]
        lynx.set_vel([2.0, 0, 0, 0, 0, 0])
        rospy.sleep(1.5)
        at_the_limit = lynx.get_state()[0][0]
        lynx.set_tau([1, 1, 1, 1, 1, 1])
        rospy.sleep(0.5)
        record(dict(after_one_second=after_one_second, at_the_limit=at_the_limit,
                    after_tau=lynx.get_state()[0][0]))
    """)
    m = match(red=script, duration=4)
    r = m.measured()
    assert abs(r["after_one_second"] - 0.3) < 0.02
    assert abs(r["at_the_limit"] - (1.4 - 0.1)) < 0.02
    assert abs(r["after_tau"] - r["at_the_limit"]) < 0.01, "set_tau does nothing"
    assert "set_tau" in m.log()


def test_is_collided_after_a_contact(write_script, match):
    # Red dives towards the turntable (its centre at (200, 200) in red's base
    # frame, its top 50 mm up), and backs off.
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        first = lynx.is_collided()
        lynx.command([0.785, 1.0, 0.9, 0.0, 0.0, 30])
        contact_at, t0 = None, rospy.get_time()
        while rospy.get_time() - t0 < 2.0:
            if lynx.is_collided() and contact_at is None:
                contact_at = rospy.get_time()
            rospy.sleep(0.02)
        lynx.command([0.0, 0.0, 0.0, 0.0, 0.0, 30])
        rospy.sleep(1.5)
        record(dict(first=first, contact_at=contact_at, later=lynx.is_collided()))
    """)
    r = match(red=script, duration=4).measured()
    assert r["first"] is False
    assert r["contact_at"] is not None and r["contact_at"] < 1.5
    assert r["later"] is False, "0.3 s after the last contact it is over"


def test_turntable_twists_are_the_rate_times_the_radius(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        rospy.sleep(1.0)
        names, poses, twists = lynx.get_object_state()
        record([(n, p[:3, 3].tolist(), t) for n, p, t in zip(names, poses, twists)])
    """)
    blocks = match(red=script, duration=2, extra=["--sensing", "exact"]).measured()
    checked = 0
    for name, p_mm, twist in blocks:
        v, w = np.array(twist[:3]), np.array(twist[3:])
        if "static" in name:
            assert np.linalg.norm(v) < 1e-3 and np.linalg.norm(w) < 1e-2
            continue
        r_m = np.array([p_mm[0], p_mm[1], 0.0]) / 1e3
        if np.linalg.norm(r_m) < 0.03:
            continue
        # Rigid rotation about the table's axis at the commanded 0.5 rad/s.
        expected = np.cross([0.0, 0.0, 0.5], r_m)
        assert np.linalg.norm(v - expected) < 0.05 * np.linalg.norm(expected), (name, v, expected)
        assert abs(w[2] - 0.5) < 0.025, (name, w)
        checked += 1
    assert checked >= 3


def test_clock_rate_and_rospy_on_match_time(write_script, match):
    script = write_script("""
        import sys, time
        import rospy
        from arm_controller import ArmController
        rospy.init_node("clock")
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        start = rospy.get_time()
        rate, ticks = rospy.Rate(10), []
        for _ in range(5):
            rate.sleep()
            ticks.append(rospy.get_time())
        t = rospy.Time.now()
        rospy.sleep(rospy.Duration(0, 500000000))
        elapsed = (rospy.Time.now() - t).to_sec()
        m0 = time.monotonic()
        time.sleep(0.25)
        slept = time.monotonic() - m0
        wall = time.time()
        rospy.loginfo("logged at %d", 7)
        before = rospy.is_shutdown()
        rospy.signal_shutdown("done")
        record(dict(start=start, ticks=ticks, elapsed=elapsed, slept=slept, wall=wall,
                    before=before, after=rospy.is_shutdown(),
                    from_sec=rospy.Time.from_sec(1.25).to_sec()))
    """)
    m = match(red=script, duration=3)
    r = m.measured()
    assert r["start"] == 0.0, "wait_for_start returns at the start signal"
    assert np.allclose(r["ticks"], [0.1, 0.2, 0.3, 0.4, 0.5], atol=1e-9)
    assert abs(r["elapsed"] - 0.5) < 1e-9 and abs(r["slept"] - 0.26) < 0.021
    assert 1.6e9 < r["wall"] < 1.7e9, "time.time() is match time after a fixed epoch"
    assert r["before"] is False and r["after"] is True and r["from_sec"] == 1.25
    assert "[INFO] [" in m.log() and "logged at 7" in m.log()


def test_the_sensing_preset_applies_to_what_a_script_reads(write_script, match):
    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        rospy.sleep(0.5)
        seen = []
        for _ in range(10):
            names, poses, _ = lynx.get_object_state()
            seen.append(poses[names.index("cube_static2")][:3, 3].tolist())
            rospy.sleep(0.1)
        record(seen)
    """)
    exact = np.array(match(red=script, duration=2, extra=["--sensing", "exact"]).measured())
    camera = np.array(match(red=script, duration=2, extra=["--sensing", "camera"]).measured())
    # exact: the truth, whose resting blocks settle by tens of nanometres.
    assert np.ptp(exact, axis=0).max() < 1e-3, "exact: a resting block does not move"
    assert 0.1 < np.ptp(camera, axis=0).max() < 10.0, "camera: mm noise on every sample"


def test_the_default_interpreter_is_debians_not_the_first_on_path(write_script, tmp_path):
    """Without --python a script runs on /usr/bin/python3 (numpy from
    python3-numpy), not on a python3 ahead of it on PATH (a pyenv or conda
    one, without numpy): here one that refuses to run anything."""
    fake = tmp_path / "fake_bin"
    fake.mkdir()
    (fake / "python3").write_text("#!/bin/sh\necho 'the python3 first on PATH' >&2\nexit 3\n")
    (fake / "python3").chmod(0o755)
    script = write_script("""
        import sys
        import numpy
        record({"executable": sys.executable})
    """)
    env = dict(os.environ, PATH=str(fake) + os.pathsep + os.environ.get("PATH", ""))
    proc = subprocess.run([BIN, "match", "--red", "script:" + script, "--blue", "none",
                           "--duration", "1", "--clock", "lockstep", "--json"],
                          cwd=tmp_path, capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert result["red"]["script"]["exit"] == "exit 0", result["red"]["script"]
    with open(tmp_path / "measured.json") as f:
        assert json.load(f)["executable"] == "/usr/bin/python3"
