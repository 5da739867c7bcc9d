"""Animation keys from a result: each link's centre of mass and orientation at chosen instants.

A result is a structured array or a mapping, column name -> 1-D array, with "time" (s) and, for
link i = 1..3 of the active (A) and passive (P) finger, r_A[i,k] (centre of mass, m, inertial
frame, k = x, y, z) and rot_A[i,k] (orientation of the body frame: unit axis k = 1..3 in the
inertial frame, angle k = 4 in rad).  Quaternions are (w, x, y, z).  Numpy only: the animation reads results
and the Finger's parameter tables (models/finger/tables.py), never the compiled model.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..models.finger.tables import INPUTS, FingerParams

SIDES = ("A", "P")
# the start value of the Finger's input r_O (the tables' INPUTS), where the object is drawn when a result does
# not record r_O
R_O_START = next(start for name, _, _, start in INPUTS if name == "r_O")
LINKS = tuple(f"{side}{i}" for side in SIDES for i in (1, 2, 3))  # the order of every per-link array


@dataclass(frozen=True)
class Extras:
    """What a result shows beyond the links' poses, at the keys' frames (n); None where it is not shown.

    strings: (3 pairs, 2 strings, n, 2, 3) m, each string's ends at the active and the passive pulley, in
    front of the links; taut: (3, 2, n), 1 taut, 0 slack (taut_S); at_stop: (6 joints, order LINKS, n) bool,
    tau_stop != 0; object: params.object (1 cylinder, 2 sphere, 3 plate, 0 none) with R_O (m), phi_O (rad) and
    its centre (n, 3) m (input r_O); contact: (3 passive links, n, 2, 3) m, an arrow per link ending at its
    contact point r_c_P along the contact force F_cn_P + F_ct_P, contact_scale (m/N) long, in front of the links, and
    touching: (3, n) bool (contact_P).
    """

    strings: np.ndarray | None = None
    taut: np.ndarray | None = None
    at_stop: np.ndarray | None = None
    object: int = 0
    R_O: float = 0.0
    phi_O: float = 0.0
    centre: np.ndarray | None = None
    contact: np.ndarray | None = None
    touching: np.ndarray | None = None
    contact_scale: float = 0.0  # m per N of the arrows

    def __bool__(self) -> bool:
        return self.strings is not None or self.at_stop is not None or self.object != 0


@dataclass(frozen=True)
class Keys:
    """Frames of the six links (order LINKS): time (n,) s; position (6, n, 3) m and rotation
    (6, n, 4) axis-angle (unit axis, angle in [0, 2 pi] rad), both in the inertial frame; extras: strings,
    stops, object and contact forces where the result has them (Extras)."""

    time: np.ndarray
    position: np.ndarray
    rotation: np.ndarray
    extras: Extras = Extras()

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


def pose_columns() -> list:
    """The columns a result needs for keys: time, and r_*[i,1..3] and rot_*[i,1..4] of every link."""
    return ["time"] + [
        f"{prefix}_{link[0]}[{link[1]},{k}]"
        for link in LINKS
        for prefix, n in (("r", 3), ("rot", 4))
        for k in range(1, n + 1)
    ]


def sample(result, rate: float = 50.0, params: FingerParams | None = None) -> Keys:
    """Keys at `rate` frames per second of simulated time: the result rows nearest to t_first + k/rate
    and the last row (rows are taken as they are, never interpolated); with their Extras (extras()).
    ValueError names the pose columns (pose_columns()) the result lacks."""
    missing = [n for n in pose_columns() if not _has(result, n)]
    if missing:
        raise ValueError(
            f"the result has no {', '.join(missing[:3])}{' ...' if len(missing) > 3 else ''} "
            f"({len(missing)} of the {len(pose_columns())} pose columns: time, r_A, rot_A, r_P, rot_P "
            "of every link; record the Finger's outputs)"
        )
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
        return np.column_stack(
            [np.asarray(result[f"{prefix}_{link[0]}[{link[1]},{k}]"], dtype=float)[rows] for k in range(1, n + 1)]
        )

    position = np.stack([block("r", link, 3) for link in LINKS])
    rotation = np.stack([axis_angle(same_hemisphere(quaternion(block("rot", link, 4)))) for link in LINKS])
    keys = Keys(time=t[rows], position=position, rotation=rotation)
    return replace(keys, extras=extras(result, rows, keys, params))


def _has(result, name: str) -> bool:
    names = result.dtype.names if hasattr(result, "dtype") else result.keys()
    return name in names


def _columns(result, rows, block: str, shape: tuple) -> np.ndarray:
    """block[i,j,...] of result at rows, shape shape + (len(rows),)."""
    return np.stack(
        [
            np.asarray(result[f"{block}[{','.join(str(i + 1) for i in idx)}]"], dtype=float)[rows]
            for idx in np.ndindex(*shape)
        ]
    ).reshape(shape + (-1,))


def shows(result, params: FingerParams | None = None) -> dict:
    """Which extras a result shows: strings (one-way strings in params, or a slack string in the result),
    stops (end stops on in params, or a stop torque in the result), object (params.object != 0)."""
    p = params or FingerParams()
    strings = bool(p["one_way"].any()) or (
        _has(result, "taut_S[1,1]") and bool(np.any(_columns(result, slice(None), "taut_S", (3, 2)) == 0.0))
    )
    stops = bool((p["stop_A"] | p["stop_P"]).any() or p["anatomical_limits"]) or (
        _has(result, "tau_stop_A[1]")
        and any(np.any(_columns(result, slice(None), f"tau_stop_{s}", (3,)) != 0.0) for s in SIDES)
    )
    return {"strings": strings, "stops": stops, "object": int(p["object"]) if float(p["object"]) in (1, 2, 3) else 0}


FRONT = 0.75  # strings and contact forces are drawn at z = FRONT t_z, in front of the links (and the object)
CONTACT_LENGTH = 0.03  # m: at most this long, the arrow of the 95th percentile of a result's contact forces


def extras(result, rows, keys: Keys, params: FingerParams | None = None) -> Extras:
    """The Extras of result at rows (the keys' frames), as shows() decides."""
    p = params or FingerParams()
    show = shows(result, params)
    n = len(rows)
    out: dict[str, Any] = {}
    if show["strings"]:
        out["strings"] = string_ends(keys, p)
        out["taut"] = _columns(result, rows, "taut_S", (3, 2)) if _has(result, "taut_S[1,1]") else np.ones((3, 2, n))
    if show["stops"]:
        out["at_stop"] = np.concatenate([_columns(result, rows, f"tau_stop_{s}", (3,)) != 0.0 for s in SIDES])
    if show["object"]:
        centre = np.column_stack(
            [
                np.asarray(result[f"r_O[{k}]"], dtype=float)[rows]
                if _has(result, f"r_O[{k}]")
                else np.full(n, R_O_START[k - 1])
                for k in (1, 2, 3)
            ]
        )
        out.update(object=show["object"], R_O=float(p["R_O"]), phi_O=float(p["phi_O"]), centre=centre)
        if _has(result, "F_cn_P[1,1]"):
            force = np.moveaxis(
                _columns(result, rows, "F_cn_P", (3, 3)) + _columns(result, rows, "F_ct_P", (3, 3)), -1, 1
            )  # (3, n, 3)
            point = np.moveaxis(_columns(result, rows, "r_c_P", (3, 3)), -1, 1)
            size = np.linalg.norm(force, axis=-1)
            typical = float(np.percentile(size[size > 0.0], 95)) if np.any(size > 0.0) else 0.0  # not an impact's
            scale = _round_down(CONTACT_LENGTH / typical) if typical > 0.0 else 0.0
            arrows = np.stack([point - scale * force, point], axis=2)
            arrows[..., 2] = FRONT * link_sizes(p)[:, 2].max()
            out.update(contact=arrows, contact_scale=scale, touching=_columns(result, rows, "contact_P", (3,)) != 0.0)
    return Extras(**out)


def _round_down(x: float) -> float:
    """The largest of 1, 2, 5 times a power of ten that is at most x > 0."""
    power = 10.0 ** np.floor(np.log10(x))
    return float(power * max(m for m in (1.0, 2.0, 5.0) if m * power <= x * (1 + 1e-12)))


def string_ends(keys: Keys, params: FingerParams | None = None) -> np.ndarray:
    """The two strings of each joint pair drawn straight from the active to the passive joint's pulley, (3, 2, n,
    2, 3) m: string j leaves the active pulley on side sigma = +1, -1 (j = 1, 2) of the line between the joints,
    at r_pulley_A from it, and reaches the passive pulley on the same side (like) or the other (unlike: the
    strings cross), in front of the links (z = 0.75 t_z)."""
    p = params or FingerParams()
    joints = joint_points(keys, p)[:, :, 0]  # (6, n, 3): the proximal joint of each link, i.e. joint i
    z = FRONT * link_sizes(p)[:, 2].max()
    out = np.zeros((3, 2, len(keys.time), 2, 3))
    for i in range(3):
        a, b = joints[LINKS.index(f"A{i + 1}")], joints[LINKS.index(f"P{i + 1}")]
        d = b - a
        d[:, 2] = 0.0
        length = np.linalg.norm(d, axis=-1, keepdims=True)
        d = np.divide(d, length, out=np.tile([1.0, 0.0, 0.0], (len(d), 1)), where=length > 0.0)
        normal = np.column_stack([-d[:, 1], d[:, 0], np.zeros(len(d))])
        for j, sigma in enumerate((1.0, -1.0)):
            far = sigma if p["like"][i] else -sigma
            out[i, j, :, 0] = a + sigma * p["r_pulley_A"][i, j] * normal
            out[i, j, :, 1] = b + far * p["r_pulley_P"][i, j] * normal
    out[..., 2] = z
    return out


def segment_frames(ends: np.ndarray) -> tuple:
    """Frames of a Cylinder of unit height along its y axis stretched over each segment of ends (n, 2, 3):
    translation (n, 3), rotation (n, 4) axis-angle without flips between frames, length (n,) m."""
    d = ends[:, 1] - ends[:, 0]
    length = np.linalg.norm(d, axis=-1)
    u = np.divide(d, length[:, None], out=np.tile([0.0, 1.0, 0.0], (len(d), 1)), where=length[:, None] > 1e-12)
    axis = np.cross([0.0, 1.0, 0.0], u)
    s = np.linalg.norm(axis, axis=-1)
    axis = np.divide(axis, s[:, None], out=np.tile([0.0, 0.0, 1.0], (len(d), 1)), where=s[:, None] > 1e-12)
    rotation = np.column_stack([axis, np.arctan2(s, u[:, 1])])
    return 0.5 * (ends[:, 0] + ends[:, 1]), axis_angle(same_hemisphere(quaternion(rotation))), length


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
