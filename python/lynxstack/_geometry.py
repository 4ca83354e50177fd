"""The course's geometry, the arm's kinematics and the referee."""
import json as _json
import os as _os

import numpy as _np

from . import _lynxstack


def course():
    """The course's fixed geometry in the world frame (m): a dict with
      "robot_bases": {"red": 4 x 4, "blue": 4 x 4} (X_WBase: fk and ik work
                     in a base frame; world = X_WBase @ base),
      "platforms": [{"kind": "static_a" | "static_b" | "goal", "team",
                     "top_center": (3,), "size": (3,)}, ...],
      "turntable": {"center": (2,), "radius", "top_z", "nominal_rate_rad_per_s"},
      "block_edge": the blocks' edge (m), "control_period_s": the tick (s)."""
    return _lynxstack.course()


def fk(q):
    """The end effector's pose in the base frame for joints q (5 values,
    rad): a 4 x 4 homogeneous transform, translation in m, as `lynxstack kin
    fk`."""
    q = _np.asarray(q, dtype=float)
    if q.shape != (5,):
        raise ValueError(f"fk: q must have 5 joint positions, not shape {q.shape}")
    return _lynxstack.fk(q)


def ik(T, q_reference=None):
    """Every joint solution (N x 5, rad, within the joint limits) that puts
    the end effector at T (4 x 4, base frame, m), nearest to q_reference (5
    values, rad; default q = 0) first, and `exact`: whether T's orientation
    was matched (else it was projected onto what the 5-joint arm reaches).
    As `lynxstack kin ik`; an empty (0 x 5) array when the position is out
    of reach."""
    T = _np.asarray(T, dtype=float)
    if T.shape != (4, 4):
        raise ValueError(f"ik: T must be 4 x 4, not shape {T.shape}")
    if q_reference is not None:
        q_reference = _np.asarray(q_reference, dtype=float)
        if q_reference.shape != (5,):
            raise ValueError(f"ik: q_reference must have 5 values, not shape {q_reference.shape}")
    return _lynxstack.ik(T, q_reference)


def score(state, rule="code"):
    """The course referee's result for a final world state: a path to a state
    file, or the file's content as a dict ({"units": "mm" | "m", "blocks":
    [{"name": ..., "pose": 4 x 4, world frame}, ...]}). The same dict as
    `lynxstack score STATE.json --json`. rule: "code" (as the course's
    referee.py scored) or "supported" (each block must rest on the goal or a
    supported block)."""
    if isinstance(state, (str, _os.PathLike)):
        path = _os.fspath(state)
        if not _os.path.exists(path):
            raise FileNotFoundError(f"score: {path}: no such file")
        with open(path) as f:
            text = f.read()
        source = path
    else:
        text = _json.dumps(state, default=_json_default)
        source = "<state>"
    return _lynxstack.score(text, source, rule)


def _json_default(x):
    if isinstance(x, _np.ndarray):
        return x.tolist()
    if isinstance(x, _np.generic):
        return x.item()
    raise TypeError(f"score: {type(x).__name__} is not JSON")
