"""The turntable's rate and centre from timestamped block poses."""
import os as _os

import numpy as _np

from . import _lynxstack


def calibrate(log, names=None, poses=None, positions=None, yaws=None, units="m",
              fix_center=None, sigma_pos=0.001, sigma_yaw_deg=1.0, no_yaw=False,
              trust_sigmas=False):
    """The turntable's rate and centre with their uncertainty, fitted on
    Ceres, as `lynxstack calibrate LOG --json` (the same dict: "omega" and
    "omega_std" in rad/s, "center" and "center_std" in m, each block's
    radius, phase and yaw, the residuals; docs/PYTHON.md).

    `log` is a sensing log's path (CSV t,name,x,y,z,qw,qx,qy,qz), or the
    samples' capture times (N, s) with `names` (N block names) and either
    `poses` (N x 4 x 4, world frame) or `positions` (N x 3, world frame)
    and `yaws` (N, rad, about world z; or None with no_yaw). Samples from
    arrays get the log reader's checks (unit quaternions, each block's
    times in order).
    units: "m" or "mm", the positions' and fix_center's unit.
    fix_center: (x, y) to hold the centre at, in `units`.
    sigma_pos: the position noise per axis (m); sigma_yaw_deg: the yaw
        noise (degrees); no_yaw: fit positions only; trust_sigmas: take the
        sigmas as the true noise (else the covariance is scaled by the
        reduced chi-square).
    A fit that fails (too few samples, an arc too short to identify the
    rate) raises RuntimeError with the command's message."""
    center = None if fix_center is None else _np.asarray(fix_center, dtype=float).reshape(2)
    settings = (units, center, float(sigma_pos), float(sigma_yaw_deg), bool(no_yaw),
                bool(trust_sigmas))
    if names is None:
        path = _os.fspath(log)
        if not _os.path.exists(path):
            raise FileNotFoundError(f"calibrate: {path}: no such file")
        return _lynxstack.calibrate_log(path, *settings)
    t = _np.asarray(log, dtype=float)
    n = t.shape[0] if t.ndim == 1 else -1
    if t.ndim != 1 or len(names) != n:
        raise ValueError(f"calibrate: t must be 1-D with one name per sample "
                         f"(t {t.shape}, {len(names)} names)")
    if poses is not None:
        poses = _np.asarray(poses, dtype=float)
        if poses.shape != (n, 4, 4):
            raise ValueError(f"calibrate: poses must be N x 4 x 4, not {poses.shape}")
        p = poses[:, :3, 3]
        q = _np.array([_quaternion(R) for R in poses[:, :3, :3]]).reshape(n, 4)
    elif positions is not None:
        p = _np.asarray(positions, dtype=float)
        if p.shape != (n, 3):
            raise ValueError(f"calibrate: positions must be N x 3, not {p.shape}")
        yaw = _np.zeros(n) if yaws is None else _np.asarray(yaws, dtype=float)
        if yaws is None and not no_yaw:
            raise ValueError("calibrate: yaws are needed unless no_yaw=True")
        if yaw.shape != (n,):
            raise ValueError(f"calibrate: yaws must be N, not {yaw.shape}")
        q = _np.stack([_np.cos(yaw / 2), _np.zeros(n), _np.zeros(n), _np.sin(yaw / 2)], axis=1)
    else:
        raise ValueError("calibrate: give poses, or positions (and yaws)")
    return _lynxstack.calibrate_samples(t, [str(x) for x in names], p, q, *settings)


def _quaternion(R):
    """[qw, qx, qy, qz] of a rotation matrix (qw >= 0)."""
    tr = _np.trace(R)
    if tr > 0:
        w = _np.sqrt(1.0 + tr) / 2
        q = [w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
             (R[1, 0] - R[0, 1]) / (4 * w)]
    else:
        i = int(_np.argmax(_np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        r = _np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        v = [0.0, 0.0, 0.0]
        v[i] = r / 2
        v[j] = (R[j, i] + R[i, j]) / (2 * r)
        v[k] = (R[k, i] + R[i, k]) / (2 * r)
        q = [(R[k, j] - R[j, k]) / (2 * r)] + v
    q = _np.array(q)
    return q if q[0] >= 0 else -q
