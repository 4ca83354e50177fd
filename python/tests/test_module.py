"""`import lynxstack` against the `lynxstack` command on the same inputs:
the same numbers, bit for bit (the command prints doubles to 17 digits);
and bad input raising the command's message as ValueError or
FileNotFoundError."""
import csv
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import lynxstack

BIN = os.environ["LYNXSTACK_BIN"]


def test_the_package_is_the_one_under_test():
    # Installed in a venv (Python.InstalledPackage), or from the build tree.
    where = os.environ.get("LYNXSTACK_EXPECT_INSTALLED")
    if where:
        assert lynxstack.__file__.startswith(where), lynxstack.__file__
    else:
        assert os.path.join("build", "python") in lynxstack.__file__ or "PYTHONPATH" in os.environ


def cli(*args):
    out = subprocess.run([BIN, *map(str, args)], check=True, capture_output=True, text=True)
    return out.stdout


def seeded_q(n, seed):
    # Uniform over a box a little wider than the arm's joint ranges, so that
    # poses at and beyond the limits come up too.
    rng = np.random.default_rng(seed)
    lo = np.array([-1.4, -1.2, -1.8, -1.9, -2.0])
    hi = np.array([1.4, 1.4, 1.7, 1.7, 1.5])
    return lo + (hi - lo) * rng.random((n, 5))


def test_fk_is_the_commands_pose():
    for q in seeded_q(100, 1):
        T = lynxstack.fk(q)
        d = json.loads(cli("kin", "fk", "--", *(repr(float(v)) for v in q)))
        assert T.shape == (4, 4)
        assert np.array_equal(T[:3, 3], np.array(d["p"]))
        assert np.array_equal(T[:3, :3], np.array(d["R"]))
        assert np.array_equal(T[3], [0, 0, 0, 1])


def test_ik_gives_the_commands_solutions_and_they_reach_the_pose():
    reached = 0
    for q in seeded_q(60, 2):
        T = lynxstack.fk(q)
        sol, exact = lynxstack.ik(T)
        flat = [repr(float(v)) for v in np.concatenate([T[:3, 3], T[:3, :3].ravel()])]
        d = json.loads(cli("kin", "ik", "--", *flat))
        assert sol.shape == (len(d["solutions"]), 5)
        assert exact == d["exact"]
        if len(d["solutions"]):
            assert np.array_equal(sol, np.array(d["solutions"]))
        # Every solution puts the end effector at T (1e-9 m: the closed form).
        for s in sol:
            assert np.allclose(lynxstack.fk(s)[:3, 3], T[:3, 3], atol=1e-9)
        reached += len(sol) > 0
    assert reached > 10  # the seeded poses are mostly the arm's own


def test_ik_orders_solutions_by_the_reference():
    q = np.array([0.3, 0.4, -0.6, 0.5, 0.2])
    sol, _ = lynxstack.ik(lynxstack.fk(q), q_reference=q)
    assert len(sol) >= 1
    assert np.allclose(sol[0], q, atol=1e-9)


@pytest.mark.parametrize("seed", [1, 7, 12])
def test_score_is_the_commands_from_a_file_and_from_a_dict(tmp_path, seed):
    path = tmp_path / "state.json"
    cli("world", "--seed", seed, "--resting", "--out", path)
    expected = json.loads(cli("score", path, "--json"))
    assert lynxstack.score(path) == expected
    with open(path) as f:
        assert lynxstack.score(json.load(f)) == expected
    supported = json.loads(cli("score", path, "--json", "--rule", "supported"))
    assert lynxstack.score(str(path), rule="supported") == supported


def test_bad_input_raises_the_commands_message():
    with pytest.raises(ValueError, match="5 joint positions"):
        lynxstack.fk([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        lynxstack.fk([0.0, np.nan, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="4 x 4"):
        lynxstack.ik(np.eye(3))
    with pytest.raises(ValueError, match="orthonormal"):
        lynxstack.ik(np.diag([2.0, 1.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="finite"):
        lynxstack.ik(np.full((4, 4), np.inf))
    with pytest.raises(FileNotFoundError):
        lynxstack.score("/nonexistent/state.json")
    with pytest.raises(ValueError, match="unknown block"):
        lynxstack.score({"units": "mm", "blocks": [{"name": "cube_nine", "pose": np.eye(4)}]})
    with pytest.raises(ValueError, match="rule"):
        lynxstack.score({"units": "mm", "blocks": []}, rule="lenient")


# Measured times (wall clock: these and every key ending in _ms) differ
# from run to run; everything else of a match is deterministic.
TIMING_KEYS = {"wall_time_s", "planner_ms", "controller_s", "idle_wall_time_s",
               "wall_time_over_idle"}


def without_timings(d):
    if isinstance(d, dict):
        return {k: without_timings(v) for k, v in d.items()
                if k not in TIMING_KEYS and not k.endswith("_ms")}
    if isinstance(d, list):
        return [without_timings(v) for v in d]
    return d


@pytest.mark.parametrize("seed,sensing,fault", [(3, "camera", None), (5, "exact", None),
                                                (2, "camera", "noise")])
def test_match_is_the_commands(seed, sensing, fault, tmp_path):
    replay = tmp_path / "m.jsonl"
    d = lynxstack.match(red="optimal", blue="seed", seed=seed, duration=20, sensing=sensing,
                        fault=fault, replay=replay)
    args = ["match", "--red", "optimal", "--blue", "seed", "--seed", seed, "--duration", "20",
            "--sensing", sensing, "--json"]
    if fault:
        args += ["--fault", fault]
    c = json.loads(cli(*args))
    assert without_timings(d) == without_timings(c)
    assert d["red"]["score"] == c["red"]["score"] and d["seed"] == seed
    assert replay.stat().st_size > 0
    # The same seed, the same match.
    assert without_timings(lynxstack.match(seed=seed, duration=20, sensing=sensing,
                                           fault=fault)) == without_timings(d)


def test_bench_match_is_the_commands():
    d = lynxstack.bench_match(red="optimal", blue="none", first=1, last=2, duration=10)
    c = json.loads(cli("bench", "match", "--red", "optimal", "--blue", "none", "--first", 1,
                       "--last", 2, "--duration", "10", "--json", "--per-match"))
    assert without_timings(d) == without_timings(c)
    assert [m["seed"] for m in d["per_match"]] == [1, 2]


TRIAL_TIMING_COLUMNS = {"wall_time_s", "planner_ms_median", "planner_ms_max"}


def test_trials_are_the_commands(tmp_path):
    d = lynxstack.trials(test="static", trials=3, seed=4, jobs=2, out=tmp_path / "py")
    c = json.loads(cli("trials", "--test", "static", "--trials", 3, "--seed", 4, "--jobs", 2,
                       "--out", tmp_path / "cli", "--json"))
    rows, frame = d.pop("rows"), d.pop("frame", None)
    assert without_timings(d) == without_timings(c)
    with open(tmp_path / "cli" / "trials.csv", newline="") as f:
        cli_rows = list(csv.DictReader(f))
    assert [r["seed"] for r in rows] == [4, 5, 6]
    for mine, theirs in zip(rows, cli_rows):
        assert mine.keys() == theirs.keys()
        for k in mine.keys() - TRIAL_TIMING_COLUMNS:
            assert mine[k] == lynxstack._matches._csv_value(theirs[k]), k
    if frame is not None:  # pandas is there: the same rows, as columns
        assert list(frame["score"]) == [r["score"] for r in rows]


@pytest.mark.parametrize("batch", ["trials", "bench"])
def test_ctrl_c_stops_a_batch_and_kills_its_workers(batch):
    script = os.path.join(os.path.dirname(__file__), "stop_a_batch.py")
    p = subprocess.Popen([sys.executable, script, batch], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True)
    assert p.stdout.readline().strip() == "start"
    time.sleep(3.0)  # into the batch: it would take a minute or more
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=120)
    assert p.returncode == 0
    lines = out.strip().splitlines()
    assert lines[0].startswith("interrupted") and lines[0].endswith("children 0"), out
    # Stopped where the signal came (about 3 s in), not when the batch would
    # have ended (a minute or more): within a tick of a match, or the pool's
    # next wake.
    seconds = float(lines[0].split()[2])
    assert seconds < 10.0, out
    assert lines[1] == "after optimal"


def test_compat_2020_plays_a_python_2_team_as_the_command_does(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the script's log goes to the working directory
    script = "script:" + os.path.join(SOURCE, "examples", "team_2020", "final.py")
    d = lynxstack.match(red=script, blue="none", duration=20, clock="lockstep", compat="2020")
    c = json.loads(cli("match", "--red", script, "--blue", "none", "--duration", "20",
                       "--clock", "lockstep", "--compat", "2020", "--json"))
    assert without_timings(d) == without_timings(c)
    assert d["red"]["script"]["compat"] == "2020" and d["red"]["script"]["exit"] == "exit 0"
    assert d["red"]["score"] >= 4, "two blocks stacked by 20 s"
    plain = lynxstack.match(red=script, blue="none", duration=1, clock="lockstep")
    assert plain["red"]["script"]["error"].endswith("--compat 2020 runs it)")
    with pytest.raises(ValueError, match="--compat: not 2020"):
        lynxstack.match(red=script, compat="2021")


def test_tournament_is_the_commands(tmp_path):
    d = lynxstack.tournament(["optimal", "none"], seeds=(2, 3), out=tmp_path / "py", duration=4,
                             jobs=2)
    c = json.loads(cli("tournament", "optimal", "none", "--seeds", "2-3", "--out",
                       tmp_path / "cli", "--duration", 4, "--jobs", 2, "--json"))
    rows, frame = d.pop("rows"), d.pop("frame", None)
    assert d == c and d["games"] == 4
    assert [r["game"] for r in rows] == [0, 1, 2, 3]
    assert [(r["red"], r["blue"], r["seed"]) for r in rows[:2]] == [("optimal", "none", 2),
                                                                     ("none", "optimal", 2)]
    assert d["standings"][0]["entrant"] == "optimal" and d["standings"][0]["wins"] == 4
    if frame is not None:
        assert list(frame["red_score"]) == [r["red_score"] for r in rows]
    with pytest.raises(ValueError, match="at least two ENTRANTs"):
        lynxstack.tournament(["optimal"])


def test_bad_match_arguments_raise_the_commands_message():
    with pytest.raises(ValueError, match="--red: 'bogus' is not optimal"):
        lynxstack.match(red="bogus")
    with pytest.raises(ValueError, match="--sensing"):
        lynxstack.match(sensing="radar")
    with pytest.raises(ValueError, match="--duration"):
        lynxstack.match(duration=0.0)
    with pytest.raises(ValueError, match="--fault"):
        lynxstack.match(fault="gravity")
    with pytest.raises(ValueError):
        lynxstack.bench_match(first=5, last=1)


SOURCE = os.path.join(os.path.dirname(__file__), "..", "..")
LOG = os.path.join(SOURCE, "notebooks_data", "calibration", "sim_seed1_camera_10s.csv")


def read_log(path):
    t, names, p, q = [], [], [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("t,"):
                continue
            r = line.strip().split(",")
            t.append(float(r[0]))
            names.append(r[1])
            p.append([float(v) for v in r[2:5]])
            q.append([float(v) for v in r[5:9]])
    return np.array(t), names, np.array(p), np.array(q)


def rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_calibrate_is_the_commands_from_a_log_and_from_arrays():
    expected = json.loads(cli("calibrate", LOG, "--json"))
    assert lynxstack.calibrate(LOG) == expected
    assert expected["status"] == "ok"
    t, names, p, q = read_log(LOG)
    T = np.zeros((len(t), 4, 4))
    T[:, :3, :3] = [rotation(qq) for qq in q]
    T[:, :3, 3] = p
    T[:, 3, 3] = 1.0
    from_poses = lynxstack.calibrate(t, names, poses=T)
    # The same samples but for the quaternion's round trip through a matrix
    # (1e-16): the same fit to 1e-9 relative.
    assert from_poses["omega"] == pytest.approx(expected["omega"], rel=1e-9)
    assert from_poses["omega_std"] == pytest.approx(expected["omega_std"], rel=1e-6)
    assert from_poses["center"] == pytest.approx(expected["center"], abs=1e-9)
    assert [b["name"] for b in from_poses["blocks"]] == [b["name"] for b in expected["blocks"]]
    # Positions only: the command's --no-yaw on the same log.
    no_yaw = json.loads(cli("calibrate", LOG, "--json", "--no-yaw"))
    from_positions = lynxstack.calibrate(t, names, positions=p, no_yaw=True)
    assert from_positions["omega"] == pytest.approx(no_yaw["omega"], rel=1e-12)
    assert from_positions["omega_std"] == pytest.approx(no_yaw["omega_std"], rel=1e-9)


def test_bad_calibration_input_raises():
    with pytest.raises(FileNotFoundError):
        lynxstack.calibrate("/nonexistent/log.csv")
    t, names, p, _ = read_log(LOG)
    with pytest.raises(ValueError, match="one name per sample"):
        lynxstack.calibrate(t, names[:-1], positions=p, no_yaw=True)
    with pytest.raises(ValueError, match="N x 3"):
        lynxstack.calibrate(t, names, positions=p[:, :2], no_yaw=True)
    with pytest.raises(ValueError, match="yaws are needed"):
        lynxstack.calibrate(t, names, positions=p)
    with pytest.raises(ValueError, match="--sigma-pos"):  # the command's own check
        lynxstack.calibrate(t, names, positions=p, no_yaw=True, sigma_pos=-1.0)


def test_read_replay_gives_every_frame_as_arrays(tmp_path):
    path = tmp_path / "m.jsonl"
    lynxstack.match(red="optimal", blue="seed", seed=4, duration=10, sensing="exact",
                    replay=path)
    r = lynxstack.read_replay(path)
    n = len(r["t"])
    assert n == 501  # 0 to 10 s every 20 ms
    assert np.allclose(np.diff(r["t"]), 0.02)
    assert r["poses"].shape == (n, 29, 7)  # 13 blocks, 8 bodies an arm
    assert all(name.startswith("cube_") for name in r["bodies"][:13])
    assert np.allclose(np.linalg.norm(r["poses"][:, :, 3:], axis=2), 1.0, atol=1e-6)
    assert r["gripper_mm"]["red"].shape == (n,)
    # The optimal policy's tracker believes a rate near the table's 0.5
    # rad/s once it has one; the seed policy estimates none.
    omega = r["belief"]["red"]["omega"]
    assert np.nanmedian(omega[r["t"] > 3.0]) == pytest.approx(0.5, abs=0.01)
    assert "blue" not in r["belief"] or np.all(np.isnan(r["belief"]["blue"]["omega"]))
    lines = [json.loads(line) for line in open(path)]
    assert len(r["events"]) == sum("event" in d for d in lines)
    assert set(r["skills"]) == {"red", "blue"}


def test_bad_replays_raise_with_the_line(tmp_path):
    with pytest.raises(FileNotFoundError):
        lynxstack.read_replay(tmp_path / "none.jsonl")
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"format": "something-else"}\n')
    with pytest.raises(ValueError, match="bad.jsonl:1: not a lynxstack replay"):
        lynxstack.read_replay(bad)
    broken = tmp_path / "broken.jsonl"
    broken.write_text('{"format": "lynxstack-replay", "bodies": []}\n{"t": 0.0, "poses": [\n')
    with pytest.raises(ValueError, match="broken.jsonl:2: not JSON"):
        lynxstack.read_replay(broken)
