"""lynxstack from Python: the library in-process, numpy arrays in and out.

    import lynxstack
    T = lynxstack.fk([0.0, 0.5, -0.5, 0.0, 0.0])      # 4 x 4, base frame, m
    q, exact = lynxstack.ik(T)                         # every solution, nearest first
    lynxstack.score("final_state.json")                # the course referee's result

Every function returns what the `lynxstack` command prints for the same
input (docs/PYTHON.md); bad input raises ValueError (or FileNotFoundError)
with the command's one-line message.
"""
import json
import os

import numpy as np

from . import _lynxstack

__all__ = ["fk", "ik", "score", "match", "bench_match"]


def _run(args):
    """`lynxstack ARGS...` in this process; its standard output, or the
    command's one-line error as ValueError (bad input) or RuntimeError."""
    code, out, err = _lynxstack.run_command([str(a) for a in args])
    if code == 0:
        return out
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


def _json_default(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(f"score: {type(x).__name__} is not JSON")
