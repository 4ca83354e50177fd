"""lynxstack.Simulator: a controller written in Python (examples/simulator/
pick_one.py) picks a static block and scores; two built-in policies stepped
to the end play `match`'s match; the same commands give the same match; the
replay holds what was commanded; bad commands raise."""
import filecmp
import os
import sys

import numpy as np
import pytest

import lynxstack

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "simulator"))
from pick_one import PickOne  # noqa: E402


def without_timings(d):
    if isinstance(d, dict):
        return {k: without_timings(v) for k, v in d.items()
                if not (k.endswith("_ms") or k == "wall_time_s")}
    if isinstance(d, list):
        return [without_timings(x) for x in d]
    return d


def pick(seed, sensing, blue="none", replay=None):
    sim = lynxstack.Simulator(seed=seed, red="commanded", blue=blue, duration=15, sensing=sensing,
                              record_replay=replay is not None)
    controller = PickOne(sim)
    name = controller.nearest_static()
    assert name is not None
    controller.run(name)
    t_placed = sim.t
    while not sim.over:
        controller.hold()
    if replay is not None:
        sim.replay(replay)
    return sim, name, t_placed


@pytest.mark.parametrize("seed,sensing,blue", [(1, "exact", "none"), (2, "camera", "none"),
                                               (3, "camera", "seed"), (4, "exact", "optimal")])
def test_a_python_controller_picks_a_static_block_and_scores(seed, sensing, blue):
    sim, name, t_placed = pick(seed, sensing, blue)
    assert t_placed < 10.0  # it was placed in the match, not cut off by its end
    red = sim.score()["red"]
    # The referee finds the block on red's goal plate, one layer up (a 10 mm
    # altitude: its centre over the plate), and scores it: 1 point of value
    # times (1 + its 1 cm of altitude), plus any side bonus.
    assert [b["name"] for b in red["blocks"]] == [name]
    assert red["blocks"][0]["altitude_mm"] == 10
    assert red["score"] >= 2
    result = sim.result()
    assert result["red"]["policy"] == "commanded"
    assert result["red"]["score"] == red["score"]
    assert result["blue"]["policy"] == blue


@pytest.mark.parametrize("seed,sensing,fault,red,blue", [
    (3, "camera", "none", "optimal", "seed"),
    (6, "exact", "noise", "seed", "optimal"),
    (8, "camera", "none", "optimal", "optimal"),
])
def test_two_policies_stepped_to_the_end_play_the_commands_match(seed, sensing, fault, red, blue):
    sim = lynxstack.Simulator(seed=seed, red=red, blue=blue, sensing=sensing, fault=fault,
                              record_replay=False)
    ticks = 0
    while not sim.over:
        sim.step()
        ticks += 1
    assert ticks == 3000  # 60 s at 50 Hz
    m = lynxstack.match(red=red, blue=blue, seed=seed, sensing=sensing,
                        fault=None if fault == "none" else fault, clock="lockstep")
    assert without_timings(sim.result()) == without_timings(m)


def test_a_team_script_plays_in_the_simulator_as_in_a_match(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the script's log goes to the working directory
    script = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "team_final",
                          "final.py")
    sim = lynxstack.Simulator(seed=2, red="optimal", blue="script:" + script,
                              python=sys.executable, duration=20, record_replay=False)
    while not sim.over:
        sim.step()
    r = sim.result()
    assert r["blue"]["script"]["exit"] == "exit 0" and r["blue"]["script"]["commands"] > 0
    m = lynxstack.match(red="optimal", blue="script:" + script, seed=2, duration=20,
                        clock="lockstep", python=sys.executable)
    assert without_timings(r) == without_timings(m)


def test_the_same_commands_give_the_same_match(tmp_path):
    a, name_a, t_a = pick(5, "camera", "seed", replay=tmp_path / "a.jsonl")
    b, name_b, t_b = pick(5, "camera", "seed", replay=tmp_path / "b.jsonl")
    assert (name_a, t_a) == (name_b, t_b)
    assert filecmp.cmp(tmp_path / "a.jsonl", tmp_path / "b.jsonl", shallow=False)
    assert without_timings(a.result()) == without_timings(b.result())


def test_the_replay_holds_the_joints_and_the_commands(tmp_path):
    sim = lynxstack.Simulator(seed=2, red="commanded", blue="seed", duration=2, sensing="exact")
    rng = np.random.default_rng(2)
    q_seen, commands = [], []
    while not sim.over:
        o = sim.observation("red")
        assert o["team"] == "red" and o["opponent"]["q"].shape == (5,)
        q_seen.append(o["q"])
        c = np.append(0.3 * rng.standard_normal(5), 30.0 * rng.random())
        commands.append(c)
        sim.step(red=c)
    q_seen.append(sim.observation("red")["q"])
    sim.replay(tmp_path / "r.jsonl")
    r = lynxstack.read_replay(tmp_path / "r.jsonl")
    assert r["header"]["version"] == 2
    assert r["t"].shape == (101,)
    arms = r["arms"]["red"]
    assert arms["q"].shape == (101, 5) and arms["q_ref"].shape == (101, 5)
    # Frame k is written after tick k's step: the joints then (exact
    # sensing observes the true joints; the replay rounds to 1e-7 rad) and
    # the command that tick applied (within the joint limits, so unchanged
    # by the guard; rounded to 1e-7 rad, 1e-6 mm).
    assert np.abs(arms["q"] - np.array(q_seen)).max() <= 1e-7
    within = np.array([np.all(np.abs(c[:5]) < 0.9) for c in commands])
    assert within.sum() > 50
    assert np.abs(arms["q_ref"][1:][within] - np.array(commands)[within, :5]).max() <= 1e-7
    assert np.abs(arms["gripper_ref_mm"][1:] - np.array(commands)[:, 5]).max() <= 1e-6
    # Blue's arm is the seed policy's: its joints are there too.
    assert np.isfinite(r["arms"]["blue"]["q"]).all()


def test_the_replay_can_be_saved_mid_match_and_the_match_goes_on(tmp_path):
    sim = lynxstack.Simulator(seed=1, red="optimal", blue="seed", duration=1)
    for _ in range(20):
        sim.step()
    sim.replay(tmp_path / "early.jsonl")
    while not sim.over:
        sim.step()
    sim.replay(tmp_path / "late.jsonl")
    early, late = (lynxstack.read_replay(tmp_path / p) for p in ("early.jsonl", "late.jsonl"))
    assert early["t"].shape == (21,) and late["t"].shape == (51,)
    assert np.array_equal(early["poses"], late["poses"][:21])
    assert "red" in late["skills"] and "blue" in late["skills"]


def test_bad_commands_and_settings_raise():
    sim = lynxstack.Simulator(seed=1, blue="seed", duration=0.1)
    for kwargs, message in [
        ({}, "red is commanded: its command is missing"),
        ({"red": [0] * 5}, "needs 6 values"),
        ({"red": [0, 0, 0, 0, float("nan"), 30]}, "is not finite"),
        ({"red": {"q": [0] * 5}}, "needs 'q' (5 values) and 'gripper_mm'"),
        ({"red": {"q": [0] * 5, "gripper_mm": 30, "speed": 1}}, "unknown key 'speed'"),
        ({"red": {"q": [0] * 4, "gripper_mm": 30}}, "not 6 numbers"),
        ({"red": "fast"}, "not 6 numbers"),
        ({"red": [0] * 6, "blue": [0] * 6}, "blue is driven by its policy"),
    ]:
        with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
            sim.step(**kwargs)
    with pytest.raises(ValueError, match="team must be 'red' or 'blue'"):
        sim.observation("green")
    while not sim.over:
        sim.step(red=[0, 0, 0, 0, 0, 30])
    with pytest.raises(ValueError, match="the match is over"):
        sim.step(red=[0, 0, 0, 0, 0, 30])
    sim.result()
    with pytest.raises(ValueError, match="finished by result"):
        sim.step(red=[0, 0, 0, 0, 0, 30])
    for kwargs, message in [
        ({"red": "bogus"}, "'bogus' is not optimal, seed"),
        ({"sensing": "lidar"}, "sensing must be 'camera' or 'exact'"),
        ({"fault": "sweeper"}, "the sweeper and the rammer are policies"),
        ({"fault": "gremlins"}, "fault must be none"),
        ({"duration": 0}, "duration must be in"),
        ({"duration": float("nan")}, "duration must be in"),
        ({"red": "script:/no/such/file.py"}, "cannot read"),
    ]:
        with pytest.raises(ValueError, match=message):
            lynxstack.Simulator(**kwargs)
    no_replay = lynxstack.Simulator(seed=1, duration=0.1, record_replay=False)
    with pytest.raises(ValueError, match="keeps no replay"):
        no_replay.replay("x.jsonl")


def hold_until(sim, t_s):
    """Steps red, commanded, holding its start pose, until t_s."""
    q = list(sim.observation("red")["q"]) + [30.0]
    while sim.t < t_s - 1e-9:
        sim.step(red=q)


def test_the_forecast_of_a_parked_arm_holds_it_where_it_is_in_the_world_frame():
    sim = lynxstack.Simulator(seed=5, red="commanded", blue="parker", duration=12, forecast=True)
    hold_until(sim, 10.0)
    f = sim.forecast("red")
    assert f["t"] == pytest.approx(sim.t)
    # At rest: still or braking from no speed, which say the same.
    assert f["weights"]["still"] + f["weights"]["brake"] > 0.9
    assert f["period_s"] is None
    q_now = sim.observation("red")["opponent"]["q"]
    for q in f["q"]["still"]:
        np.testing.assert_allclose(q, q_now, atol=1e-12)
    assert len(f["times"]) == len(f["capsules"]) == 31
    assert f["times"][0] == pytest.approx(f["t"]) and f["times"][-1] == pytest.approx(f["t"] + 3)
    # The world frame: the parked gripper is over the table's axis, its
    # centre 95 mm up (finger tips 20 mm over the blocks), between its
    # pads' capsules (its half opening, 30 mm, and a pad's half thickness
    # from each). In red's base frame it would be 0.28 m from there.
    centre = np.array([0.0, 0.0, 0.095])

    def distance_to_axis(c):
        a, b = c[:3], c[3:6]
        s = np.clip(np.dot(centre - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
        return np.linalg.norm(centre - (a + s * (b - a)))

    nearest = min(distance_to_axis(c) for c in f["capsules"][0])
    assert 0.02 < nearest < 0.045


def test_the_forecast_of_a_swinging_arm_fits_its_period_and_predicts_it():
    # The period is fitted once the history holds one and the 3 s window
    # (from 9 s), and its predictions scored over 2 s after.
    sim = lynxstack.Simulator(seed=6, red="commanded", blue="swinger", duration=16, forecast=True)
    hold_until(sim, 13.5)
    f = sim.forecast("red")
    assert f["most_likely"] == "periodic" and f["weights"]["periodic"] > 0.5
    assert f["period_s"] == pytest.approx(6.0, rel=0.05)  # SwingerPolicy's sine
    # What it says the arm does in the next 2 s is what the arm does: each
    # joint within 0.02 rad (the swing spans 0.5 rad of the base joint).
    predicted = f["q"]["periodic"]
    for k in (5, 10, 20):
        hold_until(sim, f["times"][k])
        np.testing.assert_allclose(sim.observation("red")["opponent"]["q"], predicted[k], atol=0.02)
    assert f["error_m"]["periodic"][1] < 0.01 < f["error_m"]["still"][1]


def test_the_forecast_says_how_long_a_resting_arm_stays():
    # The hoverer rests up to 2.5 s at a spot: once its rests repeat the
    # forecast expects each to go on, and then the arm's gripper is still
    # where it was (within 1 cm, the rest clock's leave) at the end of
    # what it expects in most claims (the misses: its bobs of 2.5 cm at
    # some spots).
    # (The match runs on past the last claim's end, 28 s plus a rest.)
    sim = lynxstack.Simulator(seed=1, red="commanded", blue="hoverer", duration=40, forecast=True)

    def gripper():
        return lynxstack.fk(sim.observation("red")["opponent"]["q"])[:3, 3]

    claims = held = 0
    while sim.t < 28.0:
        hold_until(sim, sim.t + 0.3)
        f = sim.forecast("red")
        assert f["rest_remaining_s"] >= 0.0
        if f["rest_remaining_s"] < 0.2:
            continue
        p = gripper()
        hold_until(sim, f["t"] + f["rest_remaining_s"] - 0.02)
        claims += 1
        held += np.linalg.norm(gripper() - p) < 0.01
    assert claims >= 5 and held >= 0.7 * claims


def circle_red_gripper_over_the_table(sim, t_s):
    """Steps red, commanded, its gripper (pointing down) circling 5 cm
    about a point 2.8 cm from the table's axis towards red's base, 10 cm
    up, once every 4 s (all within red's reach), until t_s."""
    q = np.zeros(5)
    while sim.t < t_s - 1e-9:
        a = 2 * np.pi * sim.t / 4
        p_W = np.array([-0.02 + 0.05 * np.cos(a), -0.02 + 0.05 * np.sin(a), 0.10])
        p_B = p_W - np.array([-0.2, -0.2, 0.0])
        heading = np.arctan2(p_B[1], p_B[0])
        T = np.eye(4)
        T[:3, 0] = [np.cos(heading), np.sin(heading), 0.0]
        T[:3, 2] = [0.0, 0.0, -1.0]
        T[:3, 1] = np.cross(T[:3, 2], T[:3, 0])
        T[:3, 3] = p_B
        solutions, exact = lynxstack.ik(T, q)
        assert exact and len(solutions) > 0
        q = solutions[0]
        sim.step(red=list(q) + [30.0])


def test_the_forecast_believes_a_rammer_chases_and_a_swinger_does_not():
    # The rammer's gripper follows red's; the swinger's swings as it would
    # alone.
    for blue, chased in (("rammer", True), ("swinger", False)):
        sim = lynxstack.Simulator(seed=3, red="commanded", blue=blue, duration=8, forecast=True)
        circle_red_gripper_over_the_table(sim, 7.0)
        f = sim.forecast("red")
        assert f["chased"] == chased, blue
        if chased:
            assert f["weights"]["pursuit"] > 0.0
            # Its reach, about blue's base axis (0.2, 0.2) in the world.
            reach = [c for c in f["capsules"][0]
                     if np.allclose(c[0:2], [0.2, 0.2]) and np.allclose(c[3:5], [0.2, 0.2])]
            assert len(reach) == 1 and 0.33 < reach[0][6] < 0.35
        else:
            assert f["weights"]["pursuit"] == 0.0


def test_the_forecast_is_kept_only_when_asked_for():
    sim = lynxstack.Simulator(seed=1, red="commanded", blue="none", duration=1)
    with pytest.raises(ValueError, match="keeps no forecast"):
        sim.forecast("red")
    with pytest.raises(ValueError, match="team must be 'red' or 'blue'"):
        lynxstack.Simulator(seed=1, duration=1, forecast=True).forecast("green")
