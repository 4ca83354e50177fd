"""lynxstack from Python: the library in-process, numpy arrays in and out.

    import lynxstack
    m = lynxstack.match(red="optimal", blue="seed", seed=7, replay="m.jsonl")
    r = lynxstack.read_replay("m.jsonl")               # numpy arrays per frame
    t = lynxstack.trials(test="match", trials=20)      # rows, and a DataFrame
    fit = lynxstack.calibrate("log.csv")               # the turntable's rate, centre, std
    T = lynxstack.fk([0.0, 0.5, -0.5, 0.0, 0.0])      # 4 x 4, base frame, m
    q, exact = lynxstack.ik(T)                         # every solution, nearest first
    lynxstack.score("final_state.json")                # the course referee's result
    sim = lynxstack.Simulator(seed=3, red="commanded", blue="seed")
    sim.step(red=[0, 0, 0, 0, 0, 30])                  # one 20 ms tick of your controller

Every function returns what the `lynxstack` command prints for the same
input (docs/PYTHON.md); bad input raises ValueError (or FileNotFoundError)
with the command's one-line message; Ctrl-C stops a batch with
KeyboardInterrupt.
"""
import json
import os

import numpy as np

from . import _lynxstack

__all__ = ["course", "fk", "ik", "score", "match", "bench_match", "trials", "calibrate", "read_replay",
           "Simulator"]


def _run(args):
    """`lynxstack ARGS...` in this process; its standard output, or the
    command's one-line error as ValueError (bad input) or RuntimeError;
    KeyboardInterrupt if Ctrl-C stopped it (a batch's workers are killed
    first)."""
    code, out, err = _lynxstack.run_command([str(a) for a in args])
    if code == 0:
        return out
    if code == _lynxstack.EXIT_STOPPED:
        raise KeyboardInterrupt
    message = err.strip().splitlines()[-1] if err.strip() else f"lynxstack exited with {code}"
    if message.startswith("lynxstack: "):
        message = message[len("lynxstack: "):]
    if code == 2:
        raise ValueError(message)
    raise RuntimeError(message)


def match(red="optimal", blue="seed", seed=1, duration=60.0, sensing="camera", fault=None,
          replay=None, clock=None, python=None):
    """One simulated match, as `lynxstack match ... --json`: the same dict
    for the same arguments (same seed, same result, bit for bit). red, blue:
    "optimal", "seed", "none", "sweeper", "rammer", "script:PATH" (a team's
    script, docs/TEAM_SCRIPTS.md); duration in s of match time; sensing
    "camera" or "exact"; fault as `lynxstack trials --fault`; replay: a path
    to write the replay to (docs/REPLAY_FORMAT.md); clock and python for
    script teams."""
    args = ["match", "--red", red, "--blue", blue, "--seed", seed, "--duration", repr(float(duration)),
            "--sensing", sensing, "--json"]
    if fault is not None:
        args += ["--fault", fault]
    if replay is not None:
        args += ["--replay", os.fspath(replay)]
    if clock is not None:
        args += ["--clock", clock]
    if python is not None:
        args += ["--python", python]
    return json.loads(_run(args))


def bench_match(red="optimal", blue="seed", first=1, last=50, duration=60.0, sensing="camera",
                blocks="all", per_match=True):
    """Matches over a range of seeds, as `lynxstack bench match ... --json
    [--per-match]`: the same dict (summaries per team, and each match's
    result when per_match)."""
    args = ["bench", "match", "--red", red, "--blue", blue, "--first", first, "--last", last,
            "--duration", repr(float(duration)), "--sensing", sensing, "--blocks", blocks, "--json"]
    if per_match:
        args.append("--per-match")
    return json.loads(_run(args))


def course():
    """The course's fixed geometry in the world frame (m): a dict with
      "robot_bases": {"red": 4 x 4, "blue": 4 x 4} (X_WBase: fk and ik work
                     in a base frame; world = X_WBase @ base),
      "platforms": [{"kind": "static_a" | "static_b" | "goal", "team",
                     "top_center": (3,), "size": (3,)}, ...],
      "turntable": {"center": (2,), "radius", "top_z", "nominal_rate_rad_per_s"},
      "block_edge": the blocks' edge, "control_period_s": the tick."""
    return _lynxstack.course()


class Simulator:
    """A match one control tick (20 ms, the course's 50 Hz) at a time, for a
    controller written in Python.

        sim = lynxstack.Simulator(seed=3, red="commanded", blue="seed")
        while not sim.over:
            o = sim.observation("red")       # what red's controller sees now
            sim.step(red=my_controller(o))   # 6 numbers: q1..q5 (rad), gripper (mm)
        print(sim.score()["red"]["score"]); sim.replay("mine.jsonl")

    red, blue: "commanded" (the commands you pass to step()) or a built-in
    policy ("optimal", "seed", "none", "sweeper", "rammer", "script:PATH"),
    which then drives that arm. seed, duration (s), sensing ("camera" or
    "exact") and fault (none, dropouts, latency, noise, rate-step, knock) as
    for match(). Deterministic: the same settings and commands give the same
    match, bit for bit; with two built-in policies, stepped to the end, it
    is match()'s. record_replay keeps the replay in memory for replay();
    python is the interpreter a script team runs on.

    Each tick both teams observe the same instant, then both commands apply
    over the next 20 ms, through the course's PID controllers and the same
    command guard as every policy's (joint limits; a gripper in [-15, 30]
    mm)."""

    def __init__(self, seed=1, red="commanded", blue="seed", duration=60.0, sensing="camera",
                 fault="none", record_replay=True, python="python3"):
        self._sim = _lynxstack.Simulator(int(seed), float(duration), sensing, red, blue,
                                         "none" if fault is None else fault, bool(record_replay),
                                         python)

    @property
    def t(self):
        """The match clock (s): 0 at the start, the duration at the end."""
        return self._sim.t

    @property
    def over(self):
        """Whether the match clock has reached the duration."""
        return self._sim.over

    def observation(self, team):
        """What `team` ("red" or "blue") observes at this tick: a dict with
          "t": the match clock (s), "team",
          "q", "qd": its joints (5, rad) and their rates (rad/s),
          "gripper_mm", "gripper_rate_mm_per_s": its gripper (30 open),
          "opponent": the other arm's q, qd, gripper_mm, gripper_rate_mm_per_s,
          "blocks": the block poses sensed since its previous tick, each
                    {"name", "t": capture time (s), "pose": 4 x 4, world, m},
          "collided": whether its arm touched anything in the last 0.3 s.
        Asking twice in a tick gives the same observation."""
        return self._sim.observation(team)

    def step(self, red=None, blue=None):
        """One control period (20 ms). Each commanded team needs a command:
        six numbers (q1..q5 set-points in rad, the gripper in mm, 30 open,
        lower closes) or a dict {"q": 5 values, "gripper_mm": g, "qd": 5
        values (optional velocity feed-forward, rad/s)}. A team its policy
        drives takes none. ValueError for a missing, extra, wrongly shaped
        or non-finite command, or after the end."""
        self._sim.step(red, blue)

    def score(self):
        """The course referee's result for the world now (as score())."""
        return json.loads(self._sim.score_json())

    def replay(self, path):
        """Writes the replay of the match so far to `path` (JSON Lines,
        docs/REPLAY_FORMAT.md; `lynxstack replay` makes its page), finished
        as if the match ended now; the match can go on."""
        self._sim.replay(os.fspath(path))

    def result(self):
        """The match's result as match() gives it (a commanded team's policy
        is "commanded", with no statistics). Ends the match: no step() after."""
        return json.loads(self._sim.result_json())


def trials(test="match", trials=50, seed=1, policy="optimal", opponent=None, sensing=None,
           fault="none", jobs=None, time_limit=300.0, out=None, clock="lockstep",
           python="python3", script_timeout=5.0):
    """A batch of seeded trials, as `lynxstack trials ... --out DIR --json`:
    each trial in a worker process (`jobs` at once, default one per core),
    trial i on seed `seed` + i. test: "static", "dynamic", "untimed",
    "match" (the seed report's four) or "intercept" (the interception
    sweep); the other arguments are the command's options (docs/TRIALS.md).
    `out`: the directory for trials.csv, summary.json, settings.json (a
    temporary one, removed after, by default).

    Returns the command's summary (the dict --json prints) with
      "rows": a dict per trial, trials.csv's columns (numbers as numbers,
              empty fields as None),
      "frame": the rows as a pandas DataFrame (when pandas is installed).
    Ctrl-C stops the batch: its workers are killed, KeyboardInterrupt is
    raised, and `out` keeps nothing of it but what was written before."""
    import csv
    import tempfile

    def run(directory):
        args = ["trials", "--test", test, "--trials", trials, "--seed", seed, "--policy", policy,
                "--fault", fault, "--time-limit", repr(float(time_limit)), "--out", directory,
                "--clock", clock, "--python", python,
                "--script-timeout", repr(float(script_timeout)), "--json"]
        if opponent is not None:
            args += ["--opponent", opponent]
        if sensing is not None:
            args += ["--sensing", sensing]
        if jobs is not None:
            args += ["--jobs", jobs]
        summary = json.loads(_run(args))
        with open(os.path.join(directory, "trials.csv"), newline="") as f:
            summary["rows"] = [{k: _csv_value(v) for k, v in row.items()}
                               for row in csv.DictReader(f)]
        return summary

    if out is None:
        with tempfile.TemporaryDirectory() as d:
            summary = run(d)
    else:
        summary = run(os.fspath(out))
    try:
        import pandas
    except ImportError:
        return summary
    summary["frame"] = pandas.DataFrame(summary["rows"])
    return summary


def _csv_value(text):
    """A trials.csv field as Python reads it: int, float, None if empty,
    else the text."""
    if text == "":
        return None
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def fk(q):
    """The end effector's pose in the base frame for joints q (5 values, rad):
    a 4 x 4 homogeneous transform (m), as `lynxstack kin fk`."""
    q = np.asarray(q, dtype=float)
    if q.shape != (5,):
        raise ValueError(f"fk: q must have 5 joint positions, not shape {q.shape}")
    return _lynxstack.fk(q)


def ik(T, q_reference=None):
    """Every joint solution (N x 5, within the joint limits) that puts the end
    effector at T (4 x 4, base frame, m), nearest to q_reference (default q =
    0) first, and `exact`: whether T's orientation was matched (else it was
    projected onto what the 5-joint arm reaches). As `lynxstack kin ik`; an
    empty (0 x 5) array when the position is out of reach."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4):
        raise ValueError(f"ik: T must be 4 x 4, not shape {T.shape}")
    if q_reference is not None:
        q_reference = np.asarray(q_reference, dtype=float)
        if q_reference.shape != (5,):
            raise ValueError(f"ik: q_reference must have 5 values, not shape {q_reference.shape}")
    return _lynxstack.ik(T, q_reference)


def score(state, rule="code"):
    """The course referee's result for a final world state: a path to a state
    file, or the file's content as a dict ({"units": "mm" | "m", "blocks":
    [{"name": ..., "pose": 4 x 4}, ...]}). The same dict as `lynxstack score
    STATE.json --json`. rule: "code" (as the course's referee.py scored) or
    "supported" (each block must rest on the goal or a supported block)."""
    if isinstance(state, (str, os.PathLike)):
        path = os.fspath(state)
        if not os.path.exists(path):
            raise FileNotFoundError(f"score: {path}: no such file")
        with open(path) as f:
            text = f.read()
        source = path
    else:
        text = json.dumps(state, default=_json_default)
        source = "<state>"
    return json.loads(_lynxstack.score_json(text, source, rule))


def calibrate(log, names=None, poses=None, positions=None, yaws=None, units="m",
              fix_center=None, sigma_pos=0.001, sigma_yaw_deg=1.0, no_yaw=False,
              trust_sigmas=False):
    """The turntable's rate and centre with their uncertainty, fitted on
    Ceres, as `lynxstack calibrate LOG --json` (the same dict).

    `log` is a sensing log's path (CSV t,name,x,y,z,qw,qx,qy,qz), or the
    samples' times (s, N) with `names` (N block names) and either `poses`
    (N x 4 x 4, world frame) or `positions` (N x 3) and `yaws` (N, rad,
    about world z; or None with no_yaw). From arrays, the samples are
    written to a temporary log at full precision and fitted by the same
    command. The other arguments are the command's options."""
    if names is None:
        path = os.fspath(log)
        if not os.path.exists(path):
            raise FileNotFoundError(f"calibrate: {path}: no such file")
        return _calibrate_file(path, units, fix_center, sigma_pos, sigma_yaw_deg, no_yaw,
                               trust_sigmas)
    t = np.asarray(log, dtype=float)
    n = t.shape[0] if t.ndim == 1 else -1
    if t.ndim != 1 or len(names) != n:
        raise ValueError(f"calibrate: t must be 1-D with one name per sample "
                         f"(t {t.shape}, {len(names)} names)")
    if poses is not None:
        poses = np.asarray(poses, dtype=float)
        if poses.shape != (n, 4, 4):
            raise ValueError(f"calibrate: poses must be N x 4 x 4, not {poses.shape}")
        p = poses[:, :3, 3]
        q = np.array([_quaternion(R) for R in poses[:, :3, :3]]).reshape(n, 4)
    elif positions is not None:
        p = np.asarray(positions, dtype=float)
        if p.shape != (n, 3):
            raise ValueError(f"calibrate: positions must be N x 3, not {p.shape}")
        yaw = np.zeros(n) if yaws is None else np.asarray(yaws, dtype=float)
        if yaws is None and not no_yaw:
            raise ValueError("calibrate: yaws are needed unless no_yaw=True")
        if yaw.shape != (n,):
            raise ValueError(f"calibrate: yaws must be N, not {yaw.shape}")
        q = np.stack([np.cos(yaw / 2), np.zeros(n), np.zeros(n), np.sin(yaw / 2)], axis=1)
    else:
        raise ValueError("calibrate: give poses, or positions (and yaws)")
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "samples.csv")
        with open(path, "w") as f:
            f.write("# samples from numpy arrays (written by lynxstack.calibrate)\n")
            f.write("t,name,x,y,z,qw,qx,qy,qz\n")
            for k in range(n):
                f.write(",".join([repr(float(t[k])), str(names[k])] +
                                 [repr(float(v)) for v in p[k]] +
                                 [repr(float(v)) for v in q[k]]) + "\n")
        return _calibrate_file(path, units, fix_center, sigma_pos, sigma_yaw_deg, no_yaw,
                               trust_sigmas)


def _calibrate_file(path, units, fix_center, sigma_pos, sigma_yaw_deg, no_yaw, trust_sigmas):
    args = ["calibrate", path, "--json", "--units", units, "--sigma-pos", repr(float(sigma_pos)),
            "--sigma-yaw-deg", repr(float(sigma_yaw_deg))]
    if fix_center is not None:
        x, y = fix_center
        args += ["--fix-center", f"{float(x)!r},{float(y)!r}"]
    if no_yaw:
        args.append("--no-yaw")
    if trust_sigmas:
        args.append("--trust-sigmas")
    return json.loads(_run(args))


def _quaternion(R):
    """[qw, qx, qy, qz] of a rotation matrix (qw >= 0)."""
    tr = np.trace(R)
    if tr > 0:
        w = np.sqrt(1.0 + tr) / 2
        q = [w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
             (R[1, 0] - R[0, 1]) / (4 * w)]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        r = np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        v = [0.0, 0.0, 0.0]
        v[i] = r / 2
        v[j] = (R[j, i] + R[i, j]) / (2 * r)
        v[k] = (R[k, i] + R[i, k]) / (2 * r)
        q = [(R[k, j] - R[j, k]) / (2 * r)] + v
    q = np.array(q)
    return q if q[0] >= 0 else -q


def read_replay(path):
    """A replay (`lynxstack match --replay`, docs/REPLAY_FORMAT.md) as numpy
    arrays for plotting: a dict with
      "header": the header line (bodies, platforms, seed, ...),
      "bodies": the body names (blocks, then each arm's links and fingers),
      "t": (F,) match times, "turntable_angle": (F,),
      "gripper_mm": {"red": (F,), "blue": (F,)},
      "poses": (F, B, 7) each body's [x, y, z, qw, qx, qy, qz] (world, m),
      "arms": {team: {"q": (F, 5) its joints (rad), "q_ref": (F, 5) the
                      set-points it tracked over the tick before,
                      "gripper_ref_mm": (F,)}} (NaN in a replay written
                      before lynxstack recorded them),
      "belief": {team: {"omega": (F,), "omega_std": (F,), "grasp": (F, 3)}}
                (NaN where the controller believed nothing at that tick),
      "events": [dict, ...], "skills": {team: [dict, ...]}."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"read_replay: {path}: no such file")
    frames, events, skills = [], [], {}
    with open(path) as f:
        try:
            header = json.loads(f.readline())
        except json.JSONDecodeError as e:
            raise ValueError(f"read_replay: {path}:1: not JSON ({e.msg})") from None
        if header.get("format") != "lynxstack-replay":
            raise ValueError(f"read_replay: {path}:1: not a lynxstack replay (format: "
                             f"{header.get('format')!r})")
        for number, line in enumerate(f, start=2):
            try:
                d = json.loads(line)
            except json.JSONDecodeError as e:
                raise ValueError(f"read_replay: {path}:{number}: not JSON ({e.msg})") from None
            if "poses" in d:
                frames.append(d)
            elif "event" in d:
                events.append(d)
            elif "skills" in d:
                skills[d["skills"]["team"]] = d["skills"]["list"]
    names = [b["name"] for b in header["bodies"]]
    n = len(frames)
    out = {
        "header": header,
        "bodies": names,
        "t": np.array([d["t"] for d in frames], dtype=float),
        "turntable_angle": np.array([d["turntable_angle"] for d in frames], dtype=float),
        "gripper_mm": {team: np.array([d["gripper_mm"][team] for d in frames], dtype=float)
                       for team in ("red", "blue")},
        "poses": np.array([d["poses"] for d in frames], dtype=float).reshape(n, len(names), 7),
        "arms": {},
        "belief": {},
        "events": events,
        "skills": skills,
    }
    for team in ("red", "blue"):
        q, q_ref, g_ref = np.full((n, 5), np.nan), np.full((n, 5), np.nan), np.full(n, np.nan)
        for k, d in enumerate(frames):
            a = d.get("arms", {}).get(team)
            if a is not None:
                q[k], q_ref[k], g_ref[k] = a["q"], a["q_ref"], a["gripper_ref_mm"]
        out["arms"][team] = {"q": q, "q_ref": q_ref, "gripper_ref_mm": g_ref}
        omega, omega_std, grasp = np.full(n, np.nan), np.full(n, np.nan), np.full((n, 3), np.nan)
        seen = False
        for k, d in enumerate(frames):
            b = d.get("belief", {}).get(team)
            if b is None:
                continue
            seen = True
            if b.get("omega") is not None:
                omega[k] = b["omega"]
            if b.get("omega_std") is not None:
                omega_std[k] = b["omega_std"]
            if b.get("grasp") is not None:
                grasp[k] = b["grasp"]
        if seen:
            out["belief"][team] = {"omega": omega, "omega_std": omega_std, "grasp": grasp}
    return out


def _json_default(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(f"score: {type(x).__name__} is not JSON")
