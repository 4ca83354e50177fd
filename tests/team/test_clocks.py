"""Lockstep: the course-style example against every built-in policy and
itself, repeatable byte for byte; trials in parallel and in shards;
--red external; --verbose; a script team's statistics from the world.
(Realtime: test_realtime.py.)"""

import bisect
import filecmp
import json
import os
import shutil

import pytest


def without_timings(d):
    """A result without its measured times (wall_time_s, every *_ms)."""
    if isinstance(d, dict):
        return {k: without_timings(v) for k, v in d.items()
                if k != "wall_time_s" and not k.endswith("_ms")}
    if isinstance(d, list):
        return [without_timings(v) for v in d]
    return d


def test_the_example_stacks_its_statics_in_lockstep(example, match):
    m = match(red=example, duration=60)
    red = m.team("red")
    assert red["score"] >= 12, "at least three statics stacked"
    assert red["script"]["exit"] == "exit 0" and red["script"]["failure"] == ""
    assert red["script"]["error"] == "" and red["script"]["malformed"] == 0
    assert red["commands_held"] == {"non_finite": 0, "out_of_limit": 0}
    assert "stacked: 3 high" in m.log()


@pytest.mark.parametrize("opponent", ["optimal", "seed", "sweeper", "rammer", "script"])
def test_the_example_plays_every_opponent(example, match, opponent):
    blue = example if opponent == "script" else opponent
    m = match(red=example, blue=blue, duration=12)
    red = m.team("red")["script"]
    assert red["exit"] == "exit 0" and red["failure"] == "" and red["commands"] > 0
    if opponent == "script":
        assert m.team("blue")["script"]["commands"] > 0
        assert m.team("blue")["score"] >= 2 and m.team("red")["score"] >= 2
    if opponent in ("seed", "none"):
        assert m.team("red")["score"] >= 2


def test_lockstep_is_repeatable_byte_for_byte(example, match, tmp_path):
    first = match(red=example, blue="seed", duration=15)
    shutil.copy(tmp_path / "replay.jsonl", tmp_path / "first.jsonl")
    shutil.copy(first.team("red")["script"]["log"], tmp_path / "first.log")
    second = match(red=example, blue="seed", duration=15)
    assert filecmp.cmp(tmp_path / "replay.jsonl", tmp_path / "first.jsonl", shallow=False)
    assert filecmp.cmp(second.team("red")["script"]["log"], tmp_path / "first.log",
                       shallow=False)
    assert without_timings(first.result) == without_timings(second.result)


def test_trials_in_parallel_and_in_shards_give_the_same_rows(example, tmp_path):
    import csv
    import subprocess

    from conftest import BIN, PYTHON

    def trials(out, *extra):
        args = [BIN, "trials", "--policy", "script:" + example, "--opponent", "seed",
                "--trials", "4", "--seed", "21", "--python", PYTHON, "--out", str(out)]
        subprocess.run(args + list(extra), check=True, capture_output=True, cwd=tmp_path)

    def rows(path):
        with open(path) as f:
            return [{k: v for k, v in r.items() if k != "wall_time_s"} for r in csv.DictReader(f)]

    trials(tmp_path / "parallel", "--jobs", "2")
    trials(tmp_path / "s1", "--jobs", "1", "--shard", "1/2")
    trials(tmp_path / "s2", "--jobs", "1", "--shard", "2/2")
    subprocess.run([BIN, "trials", "merge", str(tmp_path / "s1"), str(tmp_path / "s2"),
                    "--out", str(tmp_path / "merged")], check=True, capture_output=True)
    parallel = rows(tmp_path / "parallel" / "trials.csv")
    assert parallel == rows(tmp_path / "merged" / "trials.csv")
    assert [r["policy"] for r in parallel] == ["script:" + example] * 4
    assert all(r["status"] == "ok" and int(r["score"]) >= 2 for r in parallel)
    logs = sorted(os.listdir(tmp_path / "parallel" / "scripts"))
    assert logs == ["seed-%d.red.log" % s for s in range(21, 25)]


def test_external_waits_for_a_script_started_by_hand(write_script, tmp_path):
    import json
    import re
    import socket
    import subprocess

    from conftest import BIN, PYTHON

    script = write_script("""
        import sys
        import rospy
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        lynx.wait_for_start()
        lynx.set_pos([0.4, 0, 0, 0, 0, 30])
        rospy.sleep(1.5)
        record(lynx.get_state()[0])
    """)
    match = subprocess.Popen([BIN, "match", "--red", "external", "--blue", "seed", "--duration",
                              "2", "--clock", "lockstep", "--json"], cwd=tmp_path,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    said = match.stderr.readline() + match.stderr.readline()
    command = re.search(r"LYNXSTACK_SOCKET=(\S+) LYNXSTACK_CLOCK=(\S+) PYTHONHASHSEED=0 "
                        r"(\S+) (\S+) final.py red", said)
    assert command, said
    path, clock, python, launcher = command.groups()
    assert python == PYTHON  # the interpreter a script would run on: Debian's
    env = dict(os.environ, LYNXSTACK_SOCKET=path, LYNXSTACK_CLOCK=clock, PYTHONHASHSEED="0")
    by_hand = subprocess.Popen([PYTHON, launcher, script, "red"], cwd=tmp_path, env=env)
    out, _ = match.communicate(timeout=120)
    assert by_hand.wait(timeout=60) == 0
    red = json.loads(out)["red"]
    assert red["policy"] == "external" and red["script"]["exit"] == "external"
    assert red["script"]["commands"] == 1
    with open(tmp_path / "measured.json") as f:
        assert abs(json.load(f)[0] - 0.4) < 0.02
    # Once one script connected, nobody else can: the socket is gone.
    with socket.socket(socket.AF_UNIX) as s:
        with pytest.raises(OSError):
            s.connect(path)


def test_verbose_copies_the_scripts_output(write_script, tmp_path):
    import subprocess

    from conftest import BIN, PYTHON

    script = write_script("""
        import sys
        from arm_controller import ArmController
        lynx = ArmController(sys.argv[1])
        print("hello from the script")
    """)
    proc = subprocess.run([BIN, "match", "--red", "script:" + script, "--blue", "none",
                           "--duration", "1", "--clock", "lockstep", "--python", PYTHON,
                           "--verbose"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "[red] hello from the script" in proc.stderr
    assert "hello from the script" in (tmp_path / "final.red.log").read_text()


def red_world_from_replay(path):
    """Red's grasps and goal places as its replay shows them: a hold from
    its grasp event to its release (a contact lost for 0.1 s or less not
    ending it) that lifted the block 5 mm; a lifted block let go that fell
    no more than 20 mm in the next 0.3 s and lies in red's goal box."""
    with open(path) as f:
        lines = [json.loads(line) for line in f]
    names = [b["name"] for b in lines[0]["bodies"]]
    frames = [line for line in lines if "poses" in line]
    times = [f["t"] for f in frames]

    def z(t, block):
        i = min(bisect.bisect_left(times, t - 1e-9), len(frames) - 1)
        return frames[i]["poses"][names.index(block)][2]

    def in_red_goal(p):
        return -150 < p[0] * 1e3 < -50 and -550 < p[1] * 1e3 < -450 and p[2] * 1e3 > 40

    holds = []  # [block, grasp_t, release_t]
    for e in lines:
        if e.get("arm") != "red":
            continue
        if e["event"] == "grasp":
            if holds and holds[-1][0] == e["block"] and e["t"] - holds[-1][2] <= 0.1:
                holds[-1][2] = None  # a flicker: the same hold
            else:
                holds.append([e["block"], e["t"], None])
        elif e["event"] == "release":
            holds[-1][2] = e["t"]
    grasps, places, let_go = 0, 0, {}
    for block, t0, t1 in holds:
        span = [f for f in frames if t0 <= f["t"] <= (t1 or 1e9)]
        z0 = z(t0, block)
        if max(f["poses"][names.index(block)][2] for f in span) - z0 <= 0.005:
            continue
        grasps += 1
        after = [f["poses"][names.index(block)] for f in frames if t1 < f["t"] <= t1 + 0.3]
        fell = z(t1 + 0.02, block) - min(p[2] for p in after)
        if in_red_goal(after[-1]):
            let_go[block] = t1
            places += fell <= 0.020
    return grasps, places, let_go


def test_a_script_team_s_statistics_are_the_world_s(example, match, tmp_path):
    m = match(red=example, blue="seed", duration=60, extra=["--sensing", "exact"])
    world = m.team("red")["world"]
    assert "stacked: 4 high" in m.log()
    grasps, places, let_go = red_world_from_replay(tmp_path / "replay.jsonl")
    assert (world["grasps"], world["goal_places"]) == (grasps, places) == (4, 4)
    assert world["turntable_grasps"] == 0 and world["drops"] == 0
    assert {b["block"]: b["t_s"] for b in world["scoring"]} == let_go
    # Its policy counts no skills: a script has none.
    assert m.team("red")["picks_succeeded"] == 0
