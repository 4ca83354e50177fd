"""Replays as numpy arrays."""
import json as _json
import os as _os

import numpy as _np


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
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise FileNotFoundError(f"read_replay: {path}: no such file")
    frames, events, skills = [], [], {}
    with open(path) as f:
        try:
            header = _json.loads(f.readline())
        except _json.JSONDecodeError as e:
            raise ValueError(f"read_replay: {path}:1: not JSON ({e.msg})") from None
        if header.get("format") != "lynxstack-replay":
            raise ValueError(f"read_replay: {path}:1: not a lynxstack replay (format: "
                             f"{header.get('format')!r})")
        for number, line in enumerate(f, start=2):
            try:
                d = _json.loads(line)
            except _json.JSONDecodeError as e:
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
        "t": _np.array([d["t"] for d in frames], dtype=float),
        "turntable_angle": _np.array([d["turntable_angle"] for d in frames], dtype=float),
        "gripper_mm": {team: _np.array([d["gripper_mm"][team] for d in frames], dtype=float)
                       for team in ("red", "blue")},
        "poses": _np.array([d["poses"] for d in frames], dtype=float).reshape(n, len(names), 7),
        "arms": {},
        "belief": {},
        "events": events,
        "skills": skills,
    }
    for team in ("red", "blue"):
        q, q_ref, g_ref = _np.full((n, 5), _np.nan), _np.full((n, 5), _np.nan), _np.full(n, _np.nan)
        for k, d in enumerate(frames):
            a = d.get("arms", {}).get(team)
            if a is not None:
                q[k], q_ref[k], g_ref[k] = a["q"], a["q_ref"], a["gripper_ref_mm"]
        out["arms"][team] = {"q": q, "q_ref": q_ref, "gripper_ref_mm": g_ref}
        omega, omega_std, grasp = _np.full(n, _np.nan), _np.full(n, _np.nan), _np.full((n, 3), _np.nan)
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
