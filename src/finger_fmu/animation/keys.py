"""Animation keys from a result: each link's centre of mass and orientation at chosen instants.

A result is a structured array or a mapping, column name -> 1-D array, with "time" (s) and, for
link i = 1..3 of the active (A) and passive (P) finger, r_A[i,k] (centre of mass, m, inertial
frame, k = x, y, z) and rot_A[i,k] (orientation of the body frame: unit axis k = 1..3 in the
inertial frame, angle k = 4 in rad).  Quaternions are (w, x, y, z).  Numpy only.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..params import FingerParams

SIDES = ("A", "P")
LINKS = tuple(f"{side}{i}" for side in SIDES for i in (1, 2, 3))  # the order of every per-link array


@dataclass(frozen=True)
class Keys:
    """Frames of the six links (order LINKS): time (n,) s; position (6, n, 3) m and rotation
    (6, n, 4) axis-angle (unit axis, angle in [0, 2 pi] rad), both in the inertial frame."""

    time: np.ndarray
    position: np.ndarray
    rotation: np.ndarray

    @property
    def duration(self) -> float:
        """Simulated time from the first to the last frame, s."""
        return float(self.time[-1] - self.time[0])

    @property
    def fraction(self) -> np.ndarray:
        """The interpolator key of each frame: (t - t_first) / duration, in [0, 1]."""
        return (self.time - self.time[0]) / self.duration


def quaternion(rot: np.ndarray) -> np.ndarray:
    """Unit quaternions (..., 4) of axis-angle rotations rot (..., 4)."""
    rot = np.asarray(rot, dtype=float)
    axis = rot[..., :3] / np.linalg.norm(rot[..., :3], axis=-1, keepdims=True)
    half = 0.5 * rot[..., 3:]
    return np.concatenate([np.cos(half), np.sin(half) * axis], axis=-1)


def same_hemisphere(q: np.ndarray) -> np.ndarray:
    """The sequence q (n, 4) with signs chosen so that successive quaternions have dot product >= 0."""
    dots = np.sum(q[1:] * q[:-1], axis=-1)
    sign = np.cumprod(np.concatenate([[1.0], np.where(dots < 0.0, -1.0, 1.0)]))
    return q * sign[:, None]


def axis_angle(q: np.ndarray) -> np.ndarray:
    """Axis-angle (n, 4) of a sequence of unit quaternions (n, 4), angle 2 atan2(|v|, w) in [0, 2 pi].

    The sign of each q is kept (w < 0 gives an angle above pi), so a continuous quaternion sequence
    gives continuous axes and angles.  Where the rotation is the identity the axis is the previous
    frame's (the first: +z, the joint axis).
    """
    v = q[:, 1:]
    s = np.linalg.norm(v, axis=-1)
    defined = s > 1e-12
    unit = np.divide(v, s[:, None], out=np.zeros_like(v), where=defined[:, None])
    latest = np.maximum.accumulate(np.where(defined, np.arange(len(q)), -1))  # the latest frame with an axis
    axis = np.where((latest >= 0)[:, None], unit[latest], np.array([0.0, 0.0, 1.0]))
    return np.column_stack([axis, 2.0 * np.arctan2(s, q[:, 0])])


def rotation_matrix(rot: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of axis-angle rotations rot (..., 4) (Rodrigues)."""
    rot = np.asarray(rot, dtype=float)
    n = rot[..., :3] / np.linalg.norm(rot[..., :3], axis=-1, keepdims=True)
    c, s = np.cos(rot[..., 3])[..., None, None], np.sin(rot[..., 3])[..., None, None]
    x, y, z = n[..., 0], n[..., 1], n[..., 2]
    zero = np.zeros_like(x)
    cross = np.stack([np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], -2)
    return c * np.eye(3) + s * cross + (1.0 - c) * n[..., :, None] * n[..., None, :]


def sample(result, rate: float = 50.0) -> Keys:
    """Keys at `rate` frames per second of simulated time: the result rows nearest to t_first + k/rate
    and the last row (rows are taken as they are, never interpolated)."""
    t = np.asarray(result["time"], dtype=float)
    if rate <= 0.0:
        raise ValueError(f"rate = {rate} frames/s must be > 0")
    if len(t) < 2 or t[-1] <= t[0]:
        raise ValueError("the result must span a positive time")
    targets = t[0] + np.arange(int(np.floor((t[-1] - t[0]) * rate)) + 1) / rate
    right = np.clip(np.searchsorted(t, targets), 1, len(t) - 1)
    rows = np.where(targets - t[right - 1] <= t[right] - targets, right - 1, right)
    rows = np.unique(np.append(rows, len(t) - 1))
    rows = rows[np.concatenate([[True], np.diff(t[rows]) > 0.0])]  # a time recorded twice: its first row

    def block(prefix, link, n):  # (rows, n): prefix_A[i,1..n] of link "Ai"
        return np.column_stack([np.asarray(result[f"{prefix}_{link[0]}[{link[1]},{k}]"], dtype=float)[rows]
                                for k in range(1, n + 1)])

    position = np.stack([block("r", link, 3) for link in LINKS])
    rotation = np.stack([axis_angle(same_hemisphere(quaternion(block("rot", link, 4)))) for link in LINKS])
    return Keys(time=t[rows], position=position, rotation=rotation)


def link_sizes(params: FingerParams | None = None) -> np.ndarray:
    """Box size (l_x, t_y, t_z) of each link (order LINKS), m, shape (6, 3)."""
    p = params or FingerParams()
    return np.concatenate([np.column_stack([p[f"l_x_{s}"], p[f"t_y_{s}"], p[f"t_z_{s}"]]) for s in SIDES])


def to_inertial(keys: Keys, body_points: np.ndarray) -> np.ndarray:
    """Points fixed in each link's body frame, (6, m, 3) m, in the inertial frame at every frame: (6, n, m, 3)."""
    R = rotation_matrix(keys.rotation)  # (6, n, 3, 3)
    return keys.position[:, :, None, :] + np.einsum("lnij,lmj->lnmi", R, np.asarray(body_points, dtype=float))


def joint_points(keys: Keys, params: FingerParams | None = None) -> np.ndarray:
    """Proximal and distal joint of each link in the inertial frame, (6, n, 2, 3) m: body (-+l_x/2, 0, 0)."""
    half = 0.5 * link_sizes(params)[:, 0]
    return to_inertial(keys, np.stack([np.outer(half, (-1.0, 0.0, 0.0)), np.outer(half, (1.0, 0.0, 0.0))], axis=1))


def base_plate(params: FingerParams | None = None) -> tuple:
    """A landmark, not part of the model: the fixed plate through joint 1 (the base) of both fingers, behind them.

    Returns its centre (3,) m and size (3,) m, both in the inertial frame, and its length axis (3,), the unit
    vector from the passive base to the active one (+y when they coincide): the plate is the bases' segment
    plus one link thickness at each end, 0.8 link thickness wide and half a link deep, its front face one link
    depth behind the links' mid-plane.
    """
    p = params or FingerParams()
    a, b = np.asarray(p["r_base_A"], dtype=float), np.asarray(p["r_base_P"], dtype=float)
    t_y, t_z = link_sizes(p)[:, 1].max(), link_sizes(p)[:, 2].max()
    gap = np.linalg.norm(a - b)
    axis = (a - b) / gap if gap > 0.0 else np.array([0.0, 1.0, 0.0])
    centre = 0.5 * (a + b) - np.array([0.0, 0.0, 1.25 * t_z])
    return centre, np.array([gap + 2.0 * t_y, 0.8 * t_y, 0.5 * t_z]), axis
