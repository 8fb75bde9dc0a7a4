"""Retarget licensed mocap onto the character: BVH files (CMU-style skeletons) and
AMASS / SAMP SMPL-X npz files, both into `simulation.motion.Motion` clips at 30 fps.

How a frame is retargeted (both formats):

1. The source's global joint rotations are computed (BVH: channel rotations composed
   down the hierarchy; SMPL: axis-angle local rotations composed down the kinematic
   tree) and turned into our axes (x forward, y left, z up).
2. Each of our bodies takes the global rotation of one source joint, times a fixed
   rest alignment `Q`: the smallest rotation that lays our bone along the source's
   bone in the source's rest pose (a T-pose's arms are horizontal, ours hang down).
   Joints we do not have are absorbed: the spine chain's rotations all end up in our
   abdomen (we take the top of the spine's global rotation), neck + head in our
   neck, the collars in the shoulders, toes are dropped (the foot points along the
   source foot).
3. Local rotations (parent^T child) split into our hinges with
   `euler_xyz_from_matrix`; knees and elbows keep their rotation about y. Angles
   are unwrapped over time and clipped to the joint ranges.
4. The root moves with the source's hips, scaled by the ratio of leg lengths; the
   clip is shifted vertically so its lowest sole corner touches the floor, resampled
   to 30 fps and (by default) foot-locked by IK (`ik.lock_feet`).

`motion_to_bvh` and `motion_to_smplx` write our clips in those formats (a CMU-named
T-pose skeleton; SMPL joint order and axes): exchange, and the round-trip tests.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np
from scipy.spatial.transform import Rotation

from simulation import humanoid as H
from simulation.motion import Motion, euler_xyz_from_matrix, lowest_point, resample
from simulation.observations import body_states, mat_to_quat

# Our bodies' bone axes (in the body frame, zero pose): limbs hang along -z, the
# spine and head rise along +z, the feet point along +x.
BONE_AXIS = {
    "torso": (0, 0, 1), "head": (0, 0, 1),
    "right_upper_arm": (0, 0, -1), "right_lower_arm": (0, 0, -1),
    "left_upper_arm": (0, 0, -1), "left_lower_arm": (0, 0, -1),
    "right_thigh": (0, 0, -1), "right_shin": (0, 0, -1), "right_foot": (1, 0, 0),
    "left_thigh": (0, 0, -1), "left_shin": (0, 0, -1), "left_foot": (1, 0, 0),
}
_LEG = float(-(H.BODY_OFFSETS[H.BODY_NAMES.index("right_shin")][2]
               + H.BODY_OFFSETS[H.BODY_NAMES.index("right_foot")][2]))
_SLICES = []
_s = 0
for _b in H.BODIES:
    _SLICES.append((_s, _s + len(_b.joints)))
    _s += len(_b.joints)


def min_rotation(a, b) -> np.ndarray:
    """The smallest rotation taking direction a onto direction b (3x3)."""
    a = np.asarray(a, float) / np.linalg.norm(a)
    b = np.asarray(b, float) / np.linalg.norm(b)
    v = np.cross(a, b)
    c = float(np.dot(a, b))
    if c < -1 + 1e-9:  # opposite: any perpendicular axis
        axis = np.cross(a, [1.0, 0, 0])
        if np.linalg.norm(axis) < 1e-6:
            axis = np.cross(a, [0, 1.0, 0])
        return Rotation.from_rotvec(math.pi * axis / np.linalg.norm(axis)).as_matrix()
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + k + k @ k / (1 + c)


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


# ---------------------------------------------------------------------------
# The shared back end: body world rotations -> qpos
# ---------------------------------------------------------------------------


def euler_in_range(r: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Rx(a) Ry(b) Rz(c) angles (T,3) of rotations (T,3,3), choosing per frame between
    the two equivalent solutions, (a, b, c) and (a + pi, pi - b, c + pi), and their
    2 pi shifts, the one inside the joint's ranges (least outside, failing that)
    and nearest the previous frame, so a hip flexed past 90 degrees stays one
    smooth, in-range curve."""
    base = euler_xyz_from_matrix(r)
    alt = np.stack([base[:, 0] + np.pi, np.pi - base[:, 1], base[:, 2] + np.pi], axis=1)
    out = np.empty_like(base)
    shifts = np.array([-2 * np.pi, 0.0, 2 * np.pi])
    prev = None
    for f in range(len(base)):
        best, best_cost = None, np.inf
        for cand in (base[f], alt[f]):
            # per angle, the 2 pi shift that is in range / nearest the previous frame
            options = cand[:, None] + shifts[None, :]
            outside = np.maximum(lower[:, None] - options, 0) + np.maximum(options - upper[:, None], 0)
            near = np.abs(options - (prev[:, None] if prev is not None else 0.0))
            pick = np.argmin(outside * 100.0 + near, axis=1)
            chosen = options[np.arange(3), pick]
            cost = 100.0 * outside[np.arange(3), pick].sum() + near[np.arange(3), pick].sum()
            if cost < best_cost:
                best, best_cost = chosen, cost
        out[f] = best
        prev = best
    return out


def retarget(world_rot: Mapping[str, np.ndarray], pelvis_pos: np.ndarray, fps: float,
             name: str, tags: tuple[str, ...] = (), out_fps: float = 30.0, lock: bool = True,
             meta: dict | None = None) -> Motion:
    """A clip from per-frame world rotations (T,3,3) of our bodies (every body with
    hinges, plus the pelvis) and pelvis positions (T,3), both in our world axes."""
    t = len(pelvis_pos)
    qpos = np.zeros((t, H.QPOS_SIZE))
    qpos[:, 0:3] = pelvis_pos
    qpos[:, 3:7] = mat_to_quat(world_rot["pelvis"])
    for bi, body in enumerate(H.BODIES):
        s0, s1 = _SLICES[bi]
        if s1 == s0:
            continue
        parent = H.BODIES[body.parent].name
        local = np.einsum("nji,njk->nik", world_rot[parent], world_rot[body.name])
        if s1 - s0 == 3:
            ang = euler_in_range(local, H.JOINT_LOWER[s0:s1], H.JOINT_UPPER[s0:s1])
        else:  # a hinge about y: keep the rotation about y
            ang = np.unwrap(np.arctan2(local[:, 0, 2], local[:, 2, 2]))[:, None]
        qpos[:, 7 + s0:7 + s1] = ang
    qpos[:, 7:] = np.clip(qpos[:, 7:], H.JOINT_LOWER, H.JOINT_UPPER)
    qpos[:, 2] -= float(lowest_point(qpos).min())
    if abs(fps / out_fps - 1.0) < 1e-4:  # e.g. a frame time written as 0.0333333
        fps = out_fps
    m = Motion(name, float(fps), qpos, tuple(tags), dict(meta or {}))
    if abs(fps - out_fps) > 1e-6:
        m = resample(m, out_fps)
    if lock:
        from training.motions.ik import lock_feet

        m.qpos = lock_feet(m.qpos)
        m.qpos[:, 2] -= float(min(0.0, lowest_point(m.qpos).min()))
    return m


def _body_world_rotations(qpos: np.ndarray) -> dict[str, np.ndarray]:
    bs = body_states(qpos, np.zeros((len(qpos), H.QVEL_SIZE)))
    return {b.name: bs.rot[:, i] for i, b in enumerate(H.BODIES)}


# ---------------------------------------------------------------------------
# BVH
# ---------------------------------------------------------------------------


@dataclass
class BvhJoint:
    name: str
    parent: int
    offset: np.ndarray
    channels: list[str]
    end_site: np.ndarray | None = None  # offset of an "End Site" child, if any
    children: list[int] = field(default_factory=list)


@dataclass
class Bvh:
    joints: list[BvhJoint]
    frame_time: float
    frames: np.ndarray  # (T, total channels)

    @property
    def fps(self) -> float:
        return 1.0 / self.frame_time

    @property
    def num_frames(self) -> int:
        return self.frames.shape[0]

    def index(self, name: str) -> int:
        for i, j in enumerate(self.joints):
            if j.name == name:
                return i
        raise KeyError(name)

    def rest_positions(self) -> np.ndarray:
        pos = np.zeros((len(self.joints), 3))
        for i, j in enumerate(self.joints):
            pos[i] = j.offset + (pos[j.parent] if j.parent >= 0 else 0.0)
        return pos

    def global_transforms(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (T,J,3) and rotations (T,J,3,3) in the file's axes."""
        t, nj = self.num_frames, len(self.joints)
        pos = np.zeros((t, nj, 3))
        rot = np.zeros((t, nj, 3, 3))
        col = 0
        for i, j in enumerate(self.joints):
            ch = self.frames[:, col:col + len(j.channels)]
            col += len(j.channels)
            trans = np.zeros((t, 3))
            r = np.tile(np.eye(3), (t, 1, 1))
            for k, c in enumerate(j.channels):
                axis = "xyz".index(c[0].lower())
                if c.lower().endswith("position"):
                    trans[:, axis] = ch[:, k]
                else:  # rotations compose in the listed order (intrinsic)
                    r = r @ Rotation.from_euler("xyz"[axis], ch[:, k:k + 1], degrees=True).as_matrix()
            if j.parent < 0:
                pos[:, i] = j.offset + trans
                rot[:, i] = r
            else:
                pr = rot[:, j.parent]
                pos[:, i] = pos[:, j.parent] + np.einsum("nij,nj->ni", pr, j.offset + trans)
                rot[:, i] = pr @ r
        return pos, rot


def parse_bvh(text: str) -> Bvh:
    tokens = text.split()
    i = 0
    joints: list[BvhJoint] = []
    stack: list[int] = []
    pending_end = False

    def expect(tok):
        nonlocal i
        if tokens[i].upper() != tok:
            raise ValueError(f"BVH: expected {tok}, got {tokens[i]!r}")
        i += 1

    expect("HIERARCHY")
    while tokens[i].upper() != "MOTION":
        tok = tokens[i].upper()
        if tok in ("ROOT", "JOINT"):
            name = tokens[i + 1]
            i += 2
            parent = stack[-1] if stack else -1
            joints.append(BvhJoint(name, parent, np.zeros(3), []))
            if parent >= 0:
                joints[parent].children.append(len(joints) - 1)
            stack.append(len(joints) - 1)
        elif tok == "END":  # End Site
            i += 2
            pending_end = True
        elif tok == "{":
            i += 1
        elif tok == "}":
            i += 1
            if pending_end:
                pending_end = False
            else:
                stack.pop()
        elif tok == "OFFSET":
            off = np.array([float(x) for x in tokens[i + 1:i + 4]])
            i += 4
            if pending_end:
                joints[stack[-1]].end_site = off
            else:
                joints[stack[-1]].offset = off
        elif tok == "CHANNELS":
            n = int(tokens[i + 1])
            joints[stack[-1]].channels = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            raise ValueError(f"BVH: unexpected token {tokens[i]!r}")
    expect("MOTION")
    expect("FRAMES:")
    n_frames = int(tokens[i])
    i += 1
    if tokens[i].upper() != "FRAME" or tokens[i + 1].upper() != "TIME:":
        raise ValueError("BVH: expected 'Frame Time:'")
    frame_time = float(tokens[i + 2])
    i += 3
    n_ch = sum(len(j.channels) for j in joints)
    values = np.array([float(x) for x in tokens[i:i + n_frames * n_ch]])
    if values.size != n_frames * n_ch:
        raise ValueError(f"BVH: expected {n_frames} x {n_ch} values, got {values.size}")
    return Bvh(joints, frame_time, values.reshape(n_frames, n_ch))


def load_bvh(path: str | Path) -> Bvh:
    return parse_bvh(Path(path).read_text())


def _norm(name: str) -> str:
    name = name.split(":")[-1]
    return re.sub(r"[^a-z0-9]", "", name.lower())


# Our body -> source joint names tried in order (normalised: lower case, no
# punctuation, namespace dropped). CMU first, then common variants (Mixamo etc.).
BVH_NAMES = {
    "pelvis": ("hips", "hip", "pelvis", "root"),
    "left_thigh": ("leftupleg", "leftthigh", "lthigh", "leftupperleg", "lefthip"),
    "left_shin": ("leftleg", "leftshin", "lshin", "leftlowerleg", "leftknee"),
    "left_foot": ("leftfoot", "lfoot", "leftankle"),
    "left_toe": ("lefttoebase", "lefttoe", "ltoes", "lefttoes"),
    "right_thigh": ("rightupleg", "rightthigh", "rthigh", "rightupperleg", "righthip"),
    "right_shin": ("rightleg", "rightshin", "rshin", "rightlowerleg", "rightknee"),
    "right_foot": ("rightfoot", "rfoot", "rightankle"),
    "right_toe": ("righttoebase", "righttoe", "rtoes", "righttoes"),
    "neck": ("neck", "neck1"),
    "head": ("head",),
    "left_upper_arm": ("leftarm", "leftupperarm", "lupperarm", "lshoulder"),
    "left_lower_arm": ("leftforearm", "leftlowerarm", "lforearm", "leftelbow"),
    "left_hand": ("lefthand", "lhand", "leftwrist"),
    "right_upper_arm": ("rightarm", "rightupperarm", "rupperarm", "rshoulder"),
    "right_lower_arm": ("rightforearm", "rightlowerarm", "rforearm", "rightelbow"),
    "right_hand": ("righthand", "rhand", "rightwrist"),
}


def bvh_joint_map(bvh: Bvh) -> dict[str, int]:
    """Our body (and toe) -> BVH joint index; the torso is the spine joint just
    below the neck (the whole spine chain ends up in our abdomen)."""
    by_norm = {}
    for i, j in enumerate(bvh.joints):
        by_norm.setdefault(_norm(j.name), i)
    out = {}
    for body, names in BVH_NAMES.items():
        for n in names:
            if n in by_norm:
                out[body] = by_norm[n]
                break
    for need in ("pelvis", "left_thigh", "left_shin", "left_foot", "right_thigh", "right_shin",
                 "right_foot", "left_upper_arm", "left_lower_arm", "right_upper_arm",
                 "right_lower_arm", "head"):
        if need not in out:
            raise ValueError(f"BVH: no joint found for {need} (tried {BVH_NAMES[need]})")
    neck = out.get("neck", bvh.joints[out["head"]].parent)
    out["neck"] = neck
    out["torso"] = bvh.joints[neck].parent
    if out["torso"] < 0 or out["torso"] == out["pelvis"]:
        out["torso"] = neck  # no spine joint: the neck carries the chest
    return out


def _source_frame(up_axis: np.ndarray, left: np.ndarray) -> np.ndarray:
    """Rotation taking source vectors into ours: rows are our x (forward), y (left),
    z (up) written in source axes."""
    up = _unit(up_axis)
    left = _unit(left - np.dot(left, up) * up)
    fwd = np.cross(left, up)
    return np.stack([fwd, left, up])


def _bone(rest: np.ndarray, bvh: Bvh, idx: int, child: int | None) -> np.ndarray:
    if child is not None:
        return rest[child] - rest[idx]
    j = bvh.joints[idx]
    if j.end_site is not None:
        return j.end_site
    if j.children:
        return rest[j.children[0]] - rest[idx]
    return np.zeros(3)


def bvh_to_motion(bvh: Bvh, name: str = "bvh", tags: tuple[str, ...] = (), up: str = "y",
                  fps: float = 30.0, lock: bool = True, scale: float | None = None) -> Motion:
    """Retarget a parsed BVH onto the character (see the module docstring).

    `up`: the file's up axis ("y" for CMU and most exports, "z" otherwise); the
    facing is found from the hips (left = left thigh joint minus right). `scale`
    overrides the leg-length ratio that scales the root's travel."""
    jm = bvh_joint_map(bvh)
    rest = bvh.rest_positions()
    c = _source_frame(np.eye(3)["xyz".index(up)], rest[jm["left_thigh"]] - rest[jm["right_thigh"]])
    src_leg = (np.linalg.norm(rest[jm["left_shin"]] - rest[jm["left_thigh"]])
               + np.linalg.norm(rest[jm["left_foot"]] - rest[jm["left_shin"]]))
    k = scale if scale is not None else _LEG / src_leg
    pos, rot = bvh.global_transforms()
    child_of = {"torso": jm["neck"], "head": None,
                "left_upper_arm": jm["left_lower_arm"], "left_lower_arm": jm.get("left_hand"),
                "right_upper_arm": jm["right_lower_arm"], "right_lower_arm": jm.get("right_hand"),
                "left_thigh": jm["left_shin"], "left_shin": jm["left_foot"],
                "right_thigh": jm["right_shin"], "right_shin": jm["right_foot"],
                "left_foot": jm.get("left_toe"), "right_foot": jm.get("right_toe")}
    world = {"pelvis": np.einsum("ij,njk,lk->nil", c, rot[:, jm["pelvis"]], c)}
    for body, child in child_of.items():
        d = c @ _bone(rest, bvh, jm[body], child)
        if body.endswith("foot"):
            d = d * np.array([1.0, 1.0, 0.0])  # the rest pose stands on flat feet
        q = min_rotation(BONE_AXIS[body], d) if np.linalg.norm(d) > 1e-9 else np.eye(3)
        world[body] = np.einsum("ij,njk,lk,lm->nim", c, rot[:, jm[body]], c, q)
    hips = 0.5 * (pos[:, jm["left_thigh"]] + pos[:, jm["right_thigh"]])
    pelvis = k * hips @ c.T
    return retarget(world, pelvis, bvh.fps, name, tags, fps, lock,
                    meta={"source": "bvh", "scale": float(k)})


def import_bvh(path: str | Path, name: str | None = None, **kw) -> Motion:
    """Read and retarget a BVH file (keywords as `bvh_to_motion`)."""
    return bvh_to_motion(load_bvh(path), name=name or Path(path).stem, **kw)


# The CMU-named skeleton `motion_to_bvh` writes: (name, our body or None, parent,
# offset in our axes at the zero pose). Bodies marked None carry no rotation.
_T = H.BODY_OFFSETS
_BVH_SKELETON = (
    ("Hips", "pelvis", None, (0.0, 0.0, 0.0)),
    ("LeftUpLeg", "left_thigh", "Hips", tuple(_T[H.BODY_NAMES.index("left_thigh")])),
    ("LeftLeg", "left_shin", "LeftUpLeg", tuple(_T[H.BODY_NAMES.index("left_shin")])),
    ("LeftFoot", "left_foot", "LeftLeg", tuple(_T[H.BODY_NAMES.index("left_foot")])),
    ("LeftToeBase", None, "LeftFoot", (0.13, 0.0, 0.0)),
    ("RightUpLeg", "right_thigh", "Hips", tuple(_T[H.BODY_NAMES.index("right_thigh")])),
    ("RightLeg", "right_shin", "RightUpLeg", tuple(_T[H.BODY_NAMES.index("right_shin")])),
    ("RightFoot", "right_foot", "RightLeg", tuple(_T[H.BODY_NAMES.index("right_foot")])),
    ("RightToeBase", None, "RightFoot", (0.13, 0.0, 0.0)),
    ("Spine", "torso", "Hips", tuple(_T[H.BODY_NAMES.index("torso")])),
    ("Neck", "head", "Spine", tuple(_T[H.BODY_NAMES.index("head")])),
    ("Head", None, "Neck", (0.0, 0.0, 0.1)),
    ("LeftShoulder", None, "Spine", (-0.02405, 0.06, 0.2435)),
    ("LeftArm", "left_upper_arm", "LeftShoulder", (0.0, 0.12311, 0.0)),
    ("LeftForeArm", "left_lower_arm", "LeftArm", tuple(_T[H.BODY_NAMES.index("left_lower_arm")])),
    ("LeftHand", None, "LeftForeArm", tuple(_T[H.BODY_NAMES.index("left_hand")])),
    ("RightShoulder", None, "Spine", (-0.02405, -0.06, 0.2435)),
    ("RightArm", "right_upper_arm", "RightShoulder", (0.0, -0.12311, 0.0)),
    ("RightForeArm", "right_lower_arm", "RightArm", tuple(_T[H.BODY_NAMES.index("right_lower_arm")])),
    ("RightHand", None, "RightForeArm", tuple(_T[H.BODY_NAMES.index("right_hand")])),
)
# Y-up CMU axes from ours: source x = our y (left), y = our z (up), z = our x (forward).
_C_CMU = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # ours <- CMU


def motion_to_bvh(motion: Motion, units: float = 100.0, tpose: bool = True) -> str:
    """A BVH (Y-up, facing +z, CMU joint names, ZYX Euler channels) of a clip.

    With `tpose` the skeleton's rest pose has the arms straight out to the sides, as
    in CMU files; joint rotations are written relative to that rest."""
    c = _C_CMU
    world = _body_world_rotations(motion.qpos)
    sk = {n: (b, p, np.array(o)) for n, b, p, o in _BVH_SKELETON}
    # Rest offsets (ours); the T-pose lifts the arm chain to the side.
    rest_off = {n: o.copy() for n, (_, _, o) in sk.items()}
    align = {}
    for n, (b, p, o) in sk.items():
        align[n] = np.eye(3)
        if tpose and any(s in n for s in ("Arm", "Hand")) and "Shoulder" not in n:
            side = 1.0 if n.startswith("Left") else -1.0
            q = min_rotation((0, 0, -1), (0, side, 0))
            if n in ("LeftForeArm", "LeftHand", "RightForeArm", "RightHand"):
                rest_off[n] = q @ o
            align[n] = q
    # Global rotation of each BVH joint (ours axes): body rotation times the inverse
    # rest alignment; joints without a body follow their parent.
    glob = {}
    for n, (b, p, _) in sk.items():
        if b is not None:
            glob[n] = world[b] @ align[n].T
        else:
            glob[n] = glob[p]
    lines = ["HIERARCHY"]

    def emit(n: str, depth: int) -> None:
        b, p, _ = sk[n]
        pad = "  " * depth
        kids = [m for m, (_, pp, _) in sk.items() if pp == n]
        off = c.T @ rest_off[n] * units
        head = "ROOT" if p is None else "JOINT"
        lines.append(f"{pad}{head} {n}")
        lines.append(pad + "{")
        lines.append(f"{pad}  OFFSET {off[0]:.6f} {off[1]:.6f} {off[2]:.6f}")
        if p is None:
            lines.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
        else:
            lines.append(f"{pad}  CHANNELS 3 Zrotation Yrotation Xrotation")
        for m in kids:
            emit(m, depth + 1)
        if not kids:
            lines.append(f"{pad}  End Site")
            lines.append(pad + "  {")
            tip = c.T @ (align[n] @ np.array([0.0, 0.0, -0.05]) if "Hand" in n else
                         np.array([0.05, 0.0, 0.0]) if "Toe" in n else np.array([0.0, 0.0, 0.1]))
            tip = tip * units
            lines.append(f"{pad}    OFFSET {tip[0]:.6f} {tip[1]:.6f} {tip[2]:.6f}")
            lines.append(pad + "  }")
        lines.append(pad + "}")

    emit("Hips", 0)
    order = []

    def walk(n):
        order.append(n)
        for m, (_, pp, _) in sk.items():
            if pp == n:
                walk(m)

    walk("Hips")
    cols = []
    for n in order:
        _, p, _ = sk[n]
        local = glob[n] if p is None else np.einsum("nji,njk->nik", glob[p], glob[n])
        local_src = np.einsum("ij,njk,lk->nil", c.T, local, c.T)  # into CMU axes
        zyx = Rotation.from_matrix(local_src).as_euler("ZYX", degrees=True)
        if p is None:
            cols.append((motion.qpos[:, 0:3] @ c) * units)
        cols.append(zyx)
    data = np.concatenate(cols, axis=1)
    lines += ["MOTION", f"Frames: {motion.num_frames}", f"Frame Time: {1.0 / motion.fps:.10f}"]
    lines += [" ".join(f"{v:.6f}" for v in row) for row in data]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------
# SMPL / SMPL-X (AMASS, SAMP)
# ---------------------------------------------------------------------------

SMPL_JOINTS = ("pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2",
               "left_ankle", "right_ankle", "spine3", "left_foot", "right_foot", "neck",
               "left_collar", "right_collar", "head", "left_shoulder", "right_shoulder",
               "left_elbow", "right_elbow", "left_wrist", "right_wrist")
SMPL_PARENTS = (-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19)
# Our body <- the SMPL joint whose global rotation it takes.
SMPL_SOURCE = {"pelvis": "pelvis", "torso": "spine3", "head": "head",
               "left_thigh": "left_hip", "left_shin": "left_knee", "left_foot": "left_ankle",
               "right_thigh": "right_hip", "right_shin": "right_knee", "right_foot": "right_ankle",
               "left_upper_arm": "left_shoulder", "left_lower_arm": "left_elbow",
               "right_upper_arm": "right_shoulder", "right_lower_arm": "right_elbow"}
# SMPL's canonical axes: x = the body's left, y = up, z = forward. Ours <- SMPL.
_C_SMPL = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
# Bone directions of SMPL's rest (T-)pose, in our axes: arms straight out sideways,
# everything else as ours.
SMPL_REST_BONE = {"left_upper_arm": (0, 1, 0), "left_lower_arm": (0, 1, 0),
                  "right_upper_arm": (0, -1, 0), "right_lower_arm": (0, -1, 0)}
SMPL_LEG_LENGTH = 0.80  # hip-knee-ankle of the SMPL template (m), for the travel scale
_WORLD_UP = {"z": np.eye(3), "y": _C_SMPL}  # ours <- file world


def _smpl_align(body: str) -> np.ndarray:
    if body in SMPL_REST_BONE:
        return min_rotation(BONE_AXIS[body], SMPL_REST_BONE[body])
    return np.eye(3)


def _smpl_arrays(data: Mapping) -> tuple[np.ndarray, np.ndarray, float]:
    """(T,22,3) axis-angle body pose (root first), (T,3) translation, fps."""
    keys = set(data.keys())
    if "root_orient" in keys and "pose_body" in keys:
        root = np.asarray(data["root_orient"], float).reshape(-1, 3)
        body = np.asarray(data["pose_body"], float).reshape(len(root), -1)[:, :63]
        pose = np.concatenate([root, body], axis=1)
    elif "poses" in keys:
        pose = np.asarray(data["poses"], float)
        pose = pose.reshape(pose.shape[0], -1)[:, :66]
    else:
        raise ValueError("SMPL data: need 'poses' or 'root_orient' + 'pose_body'")
    trans = np.asarray(data["trans"], float).reshape(-1, 3)
    fps = None
    for k in ("mocap_framerate", "mocap_frame_rate", "fps", "frame_rate"):
        if k in keys:
            fps = float(np.asarray(data[k]))
            break
    if fps is None:
        raise ValueError("SMPL data: no frame rate ('mocap_framerate' / 'mocap_frame_rate')")
    return pose.reshape(len(pose), 22, 3), trans, fps


def smplx_to_motion(data: Mapping, name: str = "smplx", tags: tuple[str, ...] = (),
                    up: str = "z", fps: float = 30.0, lock: bool = True,
                    source_leg_length: float = SMPL_LEG_LENGTH) -> Motion:
    """Retarget SMPL / SMPL-H / SMPL-X parameters (AMASS or SAMP npz contents) onto
    the character. `up`: the data's world up axis ("z": AMASS; "y": raw SMPL/SAMP
    exports). The root travels `trans` scaled by our leg length over
    `source_leg_length` (the template's; pass the subject's for a better match)."""
    pose, trans, src_fps = _smpl_arrays(data)
    t = len(pose)
    w = _WORLD_UP[up]
    local = Rotation.from_rotvec(pose.reshape(-1, 3)).as_matrix().reshape(t, 22, 3, 3)
    glob = np.zeros_like(local)
    for j, p in enumerate(SMPL_PARENTS):
        glob[:, j] = local[:, j] if p < 0 else glob[:, p] @ local[:, j]
    c = _C_SMPL
    world = {}
    for body, joint in SMPL_SOURCE.items():
        g = glob[:, SMPL_JOINTS.index(joint)]
        # world(ours) = W . G . C^T . Q: our axes -> SMPL canonical -> posed -> our world
        world[body] = np.einsum("ij,njk,lk,lm->nim", w, g, c, _smpl_align(body))
    pelvis = (trans @ w.T) * (_LEG / source_leg_length)
    return retarget(world, pelvis, src_fps, name, tags, fps, lock,
                    meta={"source": "smplx", "scale": _LEG / source_leg_length})


def import_smplx(path: str | Path, name: str | None = None, **kw) -> Motion:
    """Read and retarget an AMASS / SAMP SMPL-X npz (keywords as `smplx_to_motion`)."""
    with np.load(path, allow_pickle=True) as z:
        data = {k: z[k] for k in z.files}
    return smplx_to_motion(data, name=name or Path(path).stem, **kw)


def motion_to_smplx(motion: Motion, source_leg_length: float = SMPL_LEG_LENGTH,
                    layout: str = "amass") -> dict[str, np.ndarray]:
    """SMPL-X parameters of a clip (AMASS conventions: Z-up world, 165-D `poses` with
    zero hands/face, or `root_orient` + `pose_body` with layout="split"). Joints we
    do not have get identity rotations: the abdomen goes into spine1, the neck into
    neck, the shoulders into the shoulder joints."""
    t = motion.num_frames
    world = _body_world_rotations(motion.qpos)
    c = _C_SMPL
    glob = np.tile(np.eye(3), (t, 22, 1, 1))
    glob_of = {}
    for body, joint in SMPL_SOURCE.items():
        glob_of[joint] = np.einsum("nij,kj,kl->nil", world[body], _smpl_align(body), c)
    for j, name in enumerate(SMPL_JOINTS):
        if name in glob_of:
            glob[:, j] = glob_of[name]
        else:  # no body of ours: no rotation of its own
            glob[:, j] = glob[:, SMPL_PARENTS[j]]
    # The spine: all the abdomen's rotation in spine1 (spine2, spine3 follow).
    glob[:, SMPL_JOINTS.index("spine1")] = glob_of["spine3"]
    glob[:, SMPL_JOINTS.index("spine2")] = glob_of["spine3"]
    glob[:, SMPL_JOINTS.index("neck")] = glob_of["head"]
    for side in ("left", "right"):
        glob[:, SMPL_JOINTS.index(f"{side}_collar")] = glob_of["spine3"]
        glob[:, SMPL_JOINTS.index(f"{side}_foot")] = glob_of[f"{side}_ankle"]
        glob[:, SMPL_JOINTS.index(f"{side}_wrist")] = glob_of[f"{side}_elbow"]
    local = np.empty_like(glob)
    for j, p in enumerate(SMPL_PARENTS):
        local[:, j] = glob[:, j] if p < 0 else np.einsum("nji,njk->nik", glob[:, p], glob[:, j])
    aa = Rotation.from_matrix(local.reshape(-1, 3, 3)).as_rotvec().reshape(t, 66)
    trans = motion.qpos[:, 0:3] * (source_leg_length / _LEG)
    out = {"trans": trans, "mocap_framerate": np.array(float(motion.fps)),
           "gender": np.array("neutral"), "betas": np.zeros(16)}
    if layout == "split":
        out.update(root_orient=aa[:, :3], pose_body=aa[:, 3:66],
                   pose_hand=np.zeros((t, 90)), pose_jaw=np.zeros((t, 3)))
    else:
        out["poses"] = np.concatenate([aa, np.zeros((t, 165 - 66))], axis=1)
    return out
