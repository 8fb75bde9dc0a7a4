"""Timed trajectories along a planned path.

The trajectory-following policy reads its target as 2D root positions at a fixed
0.1 s spacing (the next 1 s = 10 points). `timed_trajectory` walks a polyline
with a trapezoidal speed profile: it starts from rest, accelerates gently to the
walking speed, and decelerates to a stop at the end (a triangular profile when
the path is too short to reach full speed).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

DEFAULT_DT = 0.1
DEFAULT_SPEED = 1.0  # m/s
DEFAULT_ACCEL = 0.8  # m/s^2: 1.25 s and 0.63 m to reach 1 m/s


@dataclass
class Trajectory:
    times: np.ndarray  # (T,) seconds from 0, spacing dt
    positions: np.ndarray  # (T, 2) metres
    speeds: np.ndarray  # (T,) m/s along the path
    headings_deg: np.ndarray  # (T,) direction of travel (yaw, degrees)
    dt: float
    length: float
    duration: float  # time the profile reaches the end (<= times[-1])

    def __len__(self) -> int:
        return len(self.times)

    def to_dict(self) -> dict:
        r = lambda a: np.round(np.asarray(a, dtype=float), 4).tolist()  # noqa: E731
        return {"dt": self.dt, "length": round(self.length, 4), "duration": round(self.duration, 4),
                "times": r(self.times), "positions": r(self.positions), "speeds": r(self.speeds),
                "headings_deg": r(self.headings_deg)}

    @classmethod
    def from_dict(cls, d: dict) -> "Trajectory":
        return cls(times=np.asarray(d["times"], float), positions=np.asarray(d["positions"], float).reshape(-1, 2),
                   speeds=np.asarray(d["speeds"], float), headings_deg=np.asarray(d["headings_deg"], float),
                   dt=float(d["dt"]), length=float(d["length"]), duration=float(d["duration"]))


def speed_profile(length: float, speed: float, accel: float) -> tuple[float, float, float]:
    """(peak speed, time to reach it, total time) of the trapezoid."""
    if length <= 0:
        return 0.0, 0.0, 0.0
    if length <= speed * speed / accel:  # triangle: never reaches `speed`
        vp = math.sqrt(accel * length)
        ta = vp / accel
        return vp, ta, 2 * ta
    ta = speed / accel
    cruise = (length - speed * ta) / speed
    return speed, ta, 2 * ta + cruise


def _distance_at(t: np.ndarray, length: float, vp: float, ta: float, total: float, accel: float):
    t = np.clip(t, 0.0, total)
    s = np.where(t < ta, 0.5 * accel * t ** 2, 0.5 * accel * ta ** 2 + vp * (t - ta))
    td = total - t
    s = np.where(t > total - ta, length - 0.5 * accel * td ** 2, s)
    v = np.where(t < ta, accel * t, vp)
    v = np.where(t > total - ta, accel * td, v)
    return np.clip(s, 0.0, length), np.clip(v, 0.0, vp)


def timed_trajectory(path: np.ndarray, speed: float = DEFAULT_SPEED, accel: float = DEFAULT_ACCEL,
                     dt: float = DEFAULT_DT) -> Trajectory:
    """Positions every `dt` seconds along the polyline `path` (N, 2), from rest at
    path[0] to rest at path[-1]; the last sample is exactly the end point."""
    if not (speed > 0 and accel > 0 and dt > 0):
        raise ValueError("speed, accel and dt must be positive")
    pts = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(pts) == 0:
        raise ValueError("empty path")
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = np.r_[True, seg > 1e-9]
    pts = pts[keep]
    seg = seg[seg > 1e-9]
    cum = np.r_[0.0, np.cumsum(seg)]
    length = float(cum[-1])
    vp, ta, total = speed_profile(length, speed, accel)
    n = int(math.ceil(total / dt - 1e-9)) + 1 if length > 0 else 1
    times = np.arange(n) * dt
    s, v = _distance_at(times, length, vp, ta, total, accel)
    if length > 0:
        s[-1] = length
        v[-1] = 0.0
        x = np.interp(s, cum, pts[:, 0])
        y = np.interp(s, cum, pts[:, 1])
        seg_idx = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
        d = pts[seg_idx + 1] - pts[seg_idx]
        heading = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
    else:
        x, y = pts[:1, 0], pts[:1, 1]
        heading = np.zeros(1)
    return Trajectory(times=times, positions=np.stack([x, y], axis=1), speeds=v, headings_deg=heading,
                      dt=float(dt), length=length, duration=float(total))


__all__ = ["DEFAULT_DT", "DEFAULT_SPEED", "DEFAULT_ACCEL", "Trajectory", "speed_profile", "timed_trajectory"]
