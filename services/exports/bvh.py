"""BVH export of a clip: the character's own skeleton, exact hinge angles.

Convention (the same as the GLB export):
- Y up, metres (`scale=100` gives centimetres). Our world is z up; a point
  (x, y, z) of ours is (x, z, -y) in the file, a -90 degree turn about x. The
  character faces +x and its left is -z in the file. Blender's BVH importer with its
  defaults (forward -Z, up Y, scale 1) puts the character back at our own world
  coordinates, z up, facing +x.
- Hierarchy: one joint per body, named as in simulation.humanoid (pelvis is the ROOT;
  torso, head, arms, legs below it), OFFSETs from the character tables; the rest
  pose (all channels 0) is the character's zero pose: standing straight, arms down
  the sides. End Sites after the head (crown), hands (below the palm) and feet (toe tip).
- Channels: ROOT `Xposition Yposition Zposition Xrotation Zrotation Yrotation`, every
  other joint `Xrotation Zrotation Yrotation`, degrees. Our 3-DoF joints are hinges
  about the body's x, y, z composing R = Rx(a) Ry(b) Rz(c); in the y-up file those axes
  are X, -Z, Y, so the channels (X, Z, Y) hold exactly (a, -b, c), in the hinges' own
  order. 1-DoF joints (knees, elbows: our y axis) carry three channels too, with
  Zrotation = -angle and zeros in X and Y; hands have no hinges and carry three zeros.
  The ROOT's rotation is the same Euler split of the free joint's quaternion (made
  continuous from frame to frame), and its position is absolute (ROOT OFFSET 0).
- Rotations compose in the listed channel order (R = R1 R2 R3, intrinsic), the usual
  BVH reading (Blender, three.js BVHLoader, MotionBuilder).
- Frame Time: 1 / the clip's fps (1/30 s); one BVH frame per clip frame.
"""
from __future__ import annotations

import math

import numpy as np

from simulation import humanoid as H
from services.exports.common import ExportError, check_clip, local_euler_xyz, to_y_up

ROOT_CHANNELS = ("Xposition", "Yposition", "Zposition", "Xrotation", "Zrotation", "Yrotation")
JOINT_CHANNELS = ("Xrotation", "Zrotation", "Yrotation")

# End sites in the body's own frame (metres, z up): the top of the head sphere, the
# bottom of the hand sphere, the toe tip of the foot box.
END_SITES = {
    "head": (0.0, 0.0, 0.27),
    "right_hand": (0.0, 0.0, -0.04),
    "left_hand": (0.0, 0.0, -0.04),
    "right_foot": (0.1335, 0.0, -0.0225),
    "left_foot": (0.1335, 0.0, -0.0225),
}


def _children(bi: int) -> list[int]:
    return [ci for ci, c in enumerate(H.BODIES) if c.parent == bi]


def _euler_xyz_continuous(r: np.ndarray) -> np.ndarray:
    """(F, 3) angles (a, b, c) with R = Rx(a) Ry(b) Rz(c) for (F, 3, 3) rotations, the
    branch and the 2 pi turn of each frame picked closest to the frame before."""
    sb = np.clip(r[:, 0, 2], -1.0, 1.0)
    b = np.arcsin(sb)
    cb = np.cos(b)
    a = np.arctan2(-r[:, 1, 2], r[:, 2, 2])
    c = np.arctan2(-r[:, 0, 1], r[:, 0, 0])
    # Near gimbal lock (b = +-90 degrees) a and c share one degree of freedom: keep
    # the previous a and solve for c alone so the split stays continuous.
    first = np.stack([a, b, c], axis=1)
    second = np.stack([a + math.pi, math.pi - b, c + math.pi], axis=1)
    out = np.empty_like(first)
    prev = first[0]
    two_pi = 2.0 * math.pi
    for i in range(first.shape[0]):
        best = None
        for cand in (first[i], second[i]):
            cand = cand + two_pi * np.round((prev - cand) / two_pi)
            d = np.abs(cand - prev).sum()
            if best is None or d < best[0]:
                best = (d, cand)
        pick = best[1]
        if abs(cb[i]) < 1e-6 and i > 0:
            # R[1,0], R[1,1] fix a + c (b = +90) or c - a (b = -90)
            s = math.atan2(r[i, 1, 0], r[i, 1, 1])
            a_i = prev[0]
            c_i = s - a_i if sb[i] > 0 else s + a_i
            c_i += two_pi * round((prev[2] - c_i) / two_pi)
            pick = np.array([a_i, pick[1], c_i])
        out[i] = pick
        prev = pick
    return out


def _fmt3(v) -> str:
    return " ".join(f"{float(x):.6f}" for x in v)


def clip_to_bvh(clip, scale: float = 1.0) -> str:
    """The clip as BVH text (see the module docstring for the convention).

    `scale` multiplies every length: 1 for metres (the default), 100 for centimetres."""
    from simulation.observations import quat_to_mat

    clip = check_clip(clip)
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ExportError(f"scale must be a positive number, got {scale!r}")
    lines: list[str] = ["HIERARCHY"]
    order: list[int] = []

    def emit(bi: int, depth: int) -> None:
        pad = "\t" * depth
        b = H.BODIES[bi]
        order.append(bi)
        if bi == 0:
            lines.append(f"ROOT {b.name}")
            offset = np.zeros(3)
            chans = ROOT_CHANNELS
        else:
            lines.append(f"{pad}JOINT {b.name}")
            offset = to_y_up(H.BODY_OFFSETS[bi]) * scale
            chans = JOINT_CHANNELS
        lines.append(f"{pad}{{")
        lines.append(f"{pad}\tOFFSET {_fmt3(offset)}")
        lines.append(f"{pad}\tCHANNELS {len(chans)} {' '.join(chans)}")
        kids = _children(bi)
        for ci in kids:
            emit(ci, depth + 1)
        if not kids:
            end = to_y_up(np.array(END_SITES.get(b.name, (0.0, 0.0, 0.05)))) * scale
            lines.append(f"{pad}\tEnd Site")
            lines.append(f"{pad}\t{{")
            lines.append(f"{pad}\t\tOFFSET {_fmt3(end)}")
            lines.append(f"{pad}\t}}")
        lines.append(f"{pad}}}")

    emit(0, 0)
    n = clip.num_frames
    euler = local_euler_xyz(clip)  # (F, 15, 3): a, b, c of each body's hinges
    euler[:, 0] = _euler_xyz_continuous(quat_to_mat(clip.root_quat))
    # Channels X, Z, Y in the y-up file hold (a, -b, c).
    chan = np.stack([euler[..., 0], -euler[..., 1], euler[..., 2]], axis=-1)
    cols = [to_y_up(clip.root_pos) * scale]
    for bi in order:
        cols.append(np.degrees(chan[:, bi]))
    data = np.concatenate(cols, axis=1)
    lines.append("MOTION")
    lines.append(f"Frames: {n}")
    lines.append(f"Frame Time: {1.0 / float(clip.fps):.8f}")
    body = "\n".join(" ".join(f"{v:.6f}" for v in row) for row in data)
    return "\n".join(lines) + "\n" + body + "\n"


__all__ = ["clip_to_bvh", "END_SITES", "ROOT_CHANNELS", "JOINT_CHANNELS"]
