"""The one observation module: character state, discriminator features, goal features.

Training builds every policy input from these functions and so does the worker at
inference; there is no second copy. Everything works on batches, straight from
generalised coordinates (qpos, qvel) with a numpy forward-kinematics pass over the
character's tree, so observations never depend on which MuJoCo stage last ran
(after `mj_step`, `xpos` describes the state before the step).

Conventions: quaternions are (w, x, y, z); "heading frame" is the world frame turned
by the root's yaw, so observations are invariant to where the character stands and
which way it faces.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from simulation import humanoid as H

CHARACTER_STATE_DIM = 1 + 14 * 3 + 15 * 6 + 15 * 3 + 15 * 3  # 223
AMP_FRAME_DIM = 1 + 6 + 3 + 3 + H.NUM_DOF + H.NUM_DOF + len(H.KEY_BODIES) * 3  # 81
FOLLOW_POINTS = 10
FOLLOW_GOAL_DIM = FOLLOW_POINTS * 2  # 20
TRAJ_DT = 0.1  # spacing of trajectory samples and of the goal points, seconds
OBJECT_FEATURE_DIM = 3 + 6 + 2 + 24  # 35
OBJECT_GOAL_DIM = OBJECT_FEATURE_DIM + 3  # 38: object features + root target


@dataclass
class BodyStates:
    """World-frame state of the 15 bodies, batched: pos/linvel/angvel (N,15,3), rot (N,15,3,3)."""

    pos: np.ndarray
    rot: np.ndarray
    linvel: np.ndarray
    angvel: np.ndarray


def quat_to_mat(q: np.ndarray) -> np.ndarray:
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    m = np.empty(q.shape[:-1] + (3, 3))
    m[..., 0, 0] = 1 - 2 * (y * y + z * z)
    m[..., 0, 1] = 2 * (x * y - w * z)
    m[..., 0, 2] = 2 * (x * z + w * y)
    m[..., 1, 0] = 2 * (x * y + w * z)
    m[..., 1, 1] = 1 - 2 * (x * x + z * z)
    m[..., 1, 2] = 2 * (y * z - w * x)
    m[..., 2, 0] = 2 * (x * z - w * y)
    m[..., 2, 1] = 2 * (y * z + w * x)
    m[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return m


def mat_to_quat(m: np.ndarray) -> np.ndarray:
    """Rotation matrices (...,3,3) to unit quaternions (w,x,y,z) with w >= 0."""
    m = np.asarray(m, dtype=np.float64)
    t = m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2]
    cand = np.stack([
        1 + t,
        1 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2],
        1 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2],
        1 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2],
    ], axis=-1)
    k = np.argmax(cand, axis=-1)
    q = np.empty(m.shape[:-2] + (4,))
    s = np.sqrt(np.maximum(np.take_along_axis(cand, k[..., None], -1)[..., 0], 1e-12)) * 2
    # Standard branch-wise extraction, picked per element by the largest diagonal term.
    q0 = np.stack([s / 4, (m[..., 2, 1] - m[..., 1, 2]) / s, (m[..., 0, 2] - m[..., 2, 0]) / s,
                   (m[..., 1, 0] - m[..., 0, 1]) / s], -1)
    q1 = np.stack([(m[..., 2, 1] - m[..., 1, 2]) / s, s / 4, (m[..., 0, 1] + m[..., 1, 0]) / s,
                   (m[..., 0, 2] + m[..., 2, 0]) / s], -1)
    q2 = np.stack([(m[..., 0, 2] - m[..., 2, 0]) / s, (m[..., 0, 1] + m[..., 1, 0]) / s, s / 4,
                   (m[..., 1, 2] + m[..., 2, 1]) / s], -1)
    q3 = np.stack([(m[..., 1, 0] - m[..., 0, 1]) / s, (m[..., 0, 2] + m[..., 2, 0]) / s,
                   (m[..., 1, 2] + m[..., 2, 1]) / s, s / 4], -1)
    q = np.choose(k[..., None], [q0, q1, q2, q3])
    q = q * np.where(q[..., :1] < 0, -1.0, 1.0)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def axis_rotation(axis: int, angle: np.ndarray) -> np.ndarray:
    """Rotation matrices (N,3,3) about the x, y or z axis."""
    c, s = np.cos(angle), np.sin(angle)
    m = np.zeros(angle.shape + (3, 3))
    i, j = [(1, 2), (0, 2), (0, 1)][axis]
    m[..., axis, axis] = 1.0
    m[..., i, i] = c
    m[..., j, j] = c
    # Right-handed: about y the sign of the off-diagonal terms flips.
    sign = -1.0 if axis == 1 else 1.0
    m[..., i, j] = -s * sign
    m[..., j, i] = s * sign
    return m


_BODY_JOINT_SLICES = []
_start = 0
for _b in H.BODIES:
    _BODY_JOINT_SLICES.append((_start, _start + len(_b.joints), [j.axis for j in _b.joints]))
    _start += len(_b.joints)


def body_states(qpos: np.ndarray, qvel: np.ndarray) -> BodyStates:
    """Forward kinematics and velocities of all bodies from (N,35) qpos and (N,34) qvel.

    MuJoCo's free joint has its linear velocity in the world frame and its angular
    velocity in the body frame; hinges of one body compose as Rx(a) Ry(b) Rz(c).
    """
    qpos = np.atleast_2d(qpos)
    qvel = np.atleast_2d(qvel)
    n = qpos.shape[0]
    nb = H.NUM_BODIES
    pos = np.empty((n, nb, 3))
    rot = np.empty((n, nb, 3, 3))
    lin = np.empty((n, nb, 3))
    ang = np.empty((n, nb, 3))
    pos[:, 0] = qpos[:, 0:3]
    rot[:, 0] = quat_to_mat(qpos[:, 3:7])
    lin[:, 0] = qvel[:, 0:3]
    ang[:, 0] = np.einsum("nij,nj->ni", rot[:, 0], qvel[:, 3:6])
    angles = qpos[:, 7:]
    rates = qvel[:, 6:]
    for bi in range(1, nb):
        p = H.BODY_PARENTS[bi]
        rp = rot[:, p]
        r_local = None
        omega_local = np.zeros((n, 3))
        s0, s1, axes = _BODY_JOINT_SLICES[bi]
        for k, ax in enumerate(axes):
            # This hinge's axis, expressed in the parent frame, after the earlier hinges.
            e = np.zeros(3)
            e[ax] = 1.0
            axis_in_parent = e if r_local is None else r_local[:, :, ax]
            omega_local += axis_in_parent * rates[:, s0 + k:s0 + k + 1]
            rk = axis_rotation(ax, angles[:, s0 + k])
            r_local = rk if r_local is None else r_local @ rk
        offset = rp @ H.BODY_OFFSETS[bi]
        pos[:, bi] = pos[:, p] + offset
        rot[:, bi] = rp if r_local is None else rp @ r_local
        ang[:, bi] = ang[:, p] + np.einsum("nij,nj->ni", rp, omega_local)
        lin[:, bi] = lin[:, p] + np.cross(ang[:, p], offset)
    return BodyStates(pos, rot, lin, ang)


# Single-character readers for the worker's control loop: the same BodyStates from a
# live MjData. MuJoCo's own kinematics is several times cheaper than the numpy pass
# for a batch of one; check_body_states (run by the tests and on every job's first
# states) holds the two to the same numbers.

class MujocoBodyStates:
    """simulation.observations.BodyStates of the character (batch of one) from the
    model's own kinematics, refreshed in place by `read()`.

    `pos`, `rot` and `angvel` are views into MjData (xpos, xmat, cvel), so they
    change with every read(): use the states before the next physics step.
    MuJoCo's cvel is (angular, linear) at the subtree centre of mass of the root,
    in world orientation: a body origin moves with lin + ang x (xpos - com)."""

    def __init__(self, model, data):
        import mujoco

        self._mj = mujoco
        self.model, self.data = model, data
        nb = H.NUM_BODIES
        roots = set(int(r) for r in model.body_rootid[1:1 + nb])
        if roots != {1}:
            raise RuntimeError("the character must be the first body tree of the model")
        rows = slice(1, 1 + nb)
        self._xpos = data.xpos[rows]
        self._com = data.subtree_com[1]
        cvel = data.cvel[rows]
        self._w = [cvel[:, i] for i in range(3)]
        self._v = [cvel[:, 3 + i] for i in range(3)]
        self._r = np.zeros((nb, 3))
        self._rc = [self._r[:, i] for i in range(3)]
        lin = np.zeros((1, nb, 3))
        self._lc = [lin[0, :, i] for i in range(3)]
        self.bs = BodyStates(self._xpos[None], data.xmat[rows].reshape(1, nb, 3, 3), lin, cvel[None, :, 0:3])
        self._tmp = np.zeros(nb)

    def read(self) -> BodyStates:
        m, d, mj = self.model, self.data, self._mj
        mj.mj_kinematics(m, d)
        mj.mj_comPos(m, d)
        mj.mj_comVel(m, d)
        np.subtract(self._xpos, self._com, out=self._r)
        (rx, ry, rz), (wx, wy, wz), (vx, vy, vz), (lx, ly, lz) = self._rc, self._w, self._v, self._lc
        t, mul, sub, add = self._tmp, np.multiply, np.subtract, np.add
        # lin = v + w x r, one component at a time into preallocated rows
        mul(wy, rz, out=lx); sub(lx, mul(wz, ry, out=t), out=lx); add(lx, vx, out=lx)  # noqa: E702
        mul(wz, rx, out=ly); sub(ly, mul(wx, rz, out=t), out=ly); add(ly, vy, out=ly)  # noqa: E702
        mul(wx, ry, out=lz); sub(lz, mul(wy, rx, out=t), out=lz); add(lz, vz, out=lz)  # noqa: E702
        return self.bs


class NumpyBodyStates:
    """The reference: simulation.observations.body_states from qpos/qvel."""

    def __init__(self, model, data):
        import mujoco

        self._mj = mujoco
        self.model, self.data = model, data

    def read(self) -> BodyStates:
        self._mj.mj_kinematics(self.model, self.data)  # xpos/xquat for the clip
        return body_states(self.data.qpos[None, :H.QPOS_SIZE], self.data.qvel[None, :H.QVEL_SIZE])


def check_body_states(bs: BodyStates, qpos: np.ndarray, qvel: np.ndarray, tol: float = 1e-6) -> float:
    """Largest difference between `bs` and simulation.observations.body_states;
    RuntimeError above `tol`."""
    ref = body_states(qpos[None, :H.QPOS_SIZE], qvel[None, :H.QVEL_SIZE])
    err = max(float(np.abs(getattr(bs, k) - getattr(ref, k)).max()) for k in ("pos", "rot", "linvel", "angvel"))
    if not err <= tol:
        raise RuntimeError(f"body states from MuJoCo differ from simulation.observations.body_states by {err:.3g}")
    return err


def heading_yaw(rot: np.ndarray) -> np.ndarray:
    """Yaw (radians) of a body's forward (+x) axis projected on the floor."""
    return np.arctan2(rot[..., 1, 0], rot[..., 0, 0])


def yaw_matrix_inv(yaw: np.ndarray) -> np.ndarray:
    """(N,3,3) rotation taking world vectors into the heading frame."""
    c, s = np.cos(yaw), np.sin(yaw)
    m = np.zeros(yaw.shape + (3, 3))
    m[..., 0, 0] = c
    m[..., 0, 1] = s
    m[..., 1, 0] = -s
    m[..., 1, 1] = c
    m[..., 2, 2] = 1.0
    return m


def rot6d(rot: np.ndarray) -> np.ndarray:
    """6D rotation representation (Zhou et al.): the first two columns."""
    return np.concatenate([rot[..., :, 0], rot[..., :, 1]], axis=-1)


def _to_heading(hinv: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate (N,...,3) world vectors into the heading frame given (N,3,3) hinv."""
    # A batched matmul, not einsum: einsum's "n...j" path is ~15x slower at 512 rows.
    n = v.shape[0]
    return np.matmul(v.reshape(n, -1, 3), hinv.transpose(0, 2, 1)).reshape(v.shape)


def heading_inverse(bs: BodyStates) -> np.ndarray:
    """(N,3,3) rotations taking world vectors into each character's heading frame.
    character_state and the goal features take it as `hinv`, so a caller building
    both for the same states computes it once."""
    return yaw_matrix_inv(heading_yaw(bs.rot[:, 0]))


STATE_VECTORS = (H.NUM_BODIES - 1) + 2 * H.NUM_BODIES + H.NUM_BODIES + H.NUM_BODIES  # 74


def character_state_vectors(bs: BodyStates) -> np.ndarray:
    """(N, 74, 3) world-frame vectors of the character state, in its order: the 14
    bodies relative to the root, each body's rotation's first two columns (its 6D
    rotation), the 15 linear and the 15 angular velocities."""
    n, nb = bs.pos.shape[0], H.NUM_BODIES
    v = np.empty((n, STATE_VECTORS, 3))
    rot_rows = slice(nb - 1, 3 * nb - 1)
    np.subtract(bs.pos[:, 1:], bs.pos[:, :1], out=v[:, :nb - 1])
    v[:, rot_rows.start:rot_rows.stop:2] = bs.rot[..., :, 0]
    v[:, rot_rows.start + 1:rot_rows.stop:2] = bs.rot[..., :, 1]
    v[:, 3 * nb - 1:4 * nb - 1] = bs.linvel
    v[:, 4 * nb - 1:] = bs.angvel
    return v


def character_state(bs: BodyStates, hinv: np.ndarray | None = None) -> np.ndarray:
    """The method's 223-D policy state (root height; everything else in the heading
    frame): [root height, 14 bodies relative to the root (42), 15 rotations in 6D
    (90), 15 linear (45) and 15 angular (45) velocities]. `hinv`: heading_inverse(bs)
    when the caller has it."""
    n = bs.pos.shape[0]
    if hinv is None:
        hinv = heading_inverse(bs)
    out = np.empty((n, CHARACTER_STATE_DIM))
    out[:, 0] = bs.pos[:, 0, 2]
    out[:, 1:] = _to_heading(hinv, character_state_vectors(bs)).reshape(n, -1)
    return out


def amp_frame(bs: BodyStates, qpos: np.ndarray, qvel: np.ndarray) -> np.ndarray:
    """The discriminator's reduced state of one frame (81-D).

    Root height, root tilt (6D, heading removed), root linear and angular velocity in
    the heading frame, the 28 joint angles and rates, and the hands and feet relative
    to the root in the heading frame.
    """
    qpos = np.atleast_2d(qpos)
    qvel = np.atleast_2d(qvel)
    n = qpos.shape[0]
    hinv = yaw_matrix_inv(heading_yaw(bs.rot[:, 0]))
    root = bs.pos[:, 0]
    keys = _to_heading(hinv, bs.pos[:, H.KEY_BODY_IDS] - root[:, None])
    return np.concatenate([
        root[:, 2:3],
        rot6d(hinv @ bs.rot[:, 0]),
        _to_heading(hinv, bs.linvel[:, 0]),
        _to_heading(hinv, bs.angvel[:, 0]),
        qpos[:, 7:],
        qvel[:, 6:],
        keys.reshape(n, -1),
    ], axis=1)


def follow_goal(bs: BodyStates, future_xy: np.ndarray, hinv: np.ndarray | None = None) -> np.ndarray:
    """Trajectory goal: the next 10 root positions (N,10,2), relative, in the heading
    frame. `hinv`: heading_inverse(bs) when the caller has it."""
    if hinv is None:
        hinv = heading_inverse(bs)
    rel = future_xy - bs.pos[:, None, 0, :2]
    return np.matmul(rel, hinv[:, :2, :2].transpose(0, 2, 1)).reshape(rel.shape[0], -1)


def trajectory_at(traj: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Positions (n, m, 2) at times t (n, m) seconds, linear between samples, held at the end."""
    u = np.clip(t / TRAJ_DT, 0.0, traj.shape[1] - 1.0)
    i0 = np.minimum(np.floor(u).astype(np.int64), traj.shape[1] - 2)
    w = (u - i0)[..., None]
    rows = np.arange(traj.shape[0])[:, None]
    return traj[rows, i0] * (1 - w) + traj[rows, i0 + 1] * w


def future_points(traj: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """The 10 goal points, `steps` control steps after the trajectory's start: the
    target now and over the next 0.9 s. `traj` is (n, K, 2) at TRAJ_DT spacing."""
    t = steps[:, None] * H.CONTROL_DT + TRAJ_DT * np.arange(FOLLOW_POINTS)[None, :]
    return trajectory_at(traj, t)


def object_goal(bs: BodyStates, obj_pos: np.ndarray, obj_yaw: np.ndarray,
                bbox_corners: np.ndarray, target: np.ndarray, hinv: np.ndarray | None = None) -> np.ndarray:
    """Interaction goal (38-D): object position, 6D rotation, 2D facing, 8 bbox corners
    (world, (N,8,3)) and the root target, all relative to the root in the heading frame.
    `hinv`: heading_inverse(bs) when the caller has it.

    Objects rest upright, so their rotation is a yaw; the seat faces the object's +x.
    """
    n = obj_pos.shape[0]
    yaw = heading_yaw(bs.rot[:, 0])
    if hinv is None:
        hinv = yaw_matrix_inv(yaw)
    root = bs.pos[:, 0]
    rel_yaw = obj_yaw - yaw
    obj_rot = yaw_matrix_inv(-rel_yaw)  # a pure yaw rotation by rel_yaw
    points = np.concatenate([obj_pos[:, None], bbox_corners, target[:, None]], axis=1)  # (N, 10, 3)
    rel = _to_heading(hinv, points - root[:, None])
    out = np.empty((n, OBJECT_GOAL_DIM))
    out[:, 0:3] = rel[:, 0]
    out[:, 3:9] = rot6d(obj_rot)
    out[:, 9] = np.cos(rel_yaw)
    out[:, 10] = np.sin(rel_yaw)
    out[:, 11:35] = rel[:, 1:9].reshape(n, -1)
    out[:, 35:38] = rel[:, 9]
    return out


PLACE_BOX_FRONT_MARGIN = 0.05  # m the goal box of a place may reach past the seat's front edge


def place_goal_frame(obj_pos: np.ndarray, obj_yaw: float, corners: np.ndarray, whole_center: np.ndarray,
                     whole_yaw: float, place_center: np.ndarray, place_yaw: float, place_front_offset: float
                     ) -> tuple[np.ndarray, float, np.ndarray]:
    """The object as `object_goal` shows it for a sit on one place of a multi-seat
    object: a sofa-like box, as wide as the object is across the place's facing and
    centred on the place, cut off just past the place's front edge. The sit and
    get-up policies were trained on plain sofas sat on in the middle: a place is sat
    on as the middle of such a sofa. A chaise's long seat or an L's other run (beyond
    the front edge) is left out of the box; their width to one side only widens it
    on both (a box off-centre from the place drew the sit 0.2-0.4 m sideways on chaise
    and corner sofas, session 21). On a plain sofa the box is the bounding box moved
    sideways. The physics keeps the real object. Returns (position (3,), yaw (rad),
    corners (8, 3): x fastest along the place's facing, then its left, then z), world."""
    turn = float(place_yaw) - float(whole_yaw)
    c, s = math.cos(turn), math.sin(turn)
    corners = np.asarray(corners, float)
    facing = np.array([math.cos(place_yaw), math.sin(place_yaw)])
    left = np.array([-facing[1], facing[0]])
    rel = corners[:, :2] - np.asarray(place_center, float)[:2]
    half_width = 0.5 * float(np.ptp(rel @ left))
    along = rel @ facing
    u = (along.min(), min(along.max(), float(place_front_offset) + PLACE_BOX_FRONT_MARGIN))
    box = np.array([[uu, vv, zz] for zz in (corners[:, 2].min(), corners[:, 2].max())
                    for vv in (-half_width, half_width) for uu in u])
    world = np.empty_like(box)
    world[:, :2] = np.asarray(place_center, float)[:2] + box[:, :1] * facing + box[:, 1:2] * left
    world[:, 2] = box[:, 2]
    pos = np.array(obj_pos, dtype=float)
    moved = pos[:2] - np.asarray(whole_center, float)[:2]
    pos[0] = c * moved[0] - s * moved[1] + float(place_center[0])
    pos[1] = s * moved[0] + c * moved[1] + float(place_center[1])
    return pos, float(obj_yaw) + turn, world


GETUP_STEP_FORWARD = 0.35  # metres ahead of the feet, along the seat's facing


def getup_target(bs: BodyStates, facing_xy: np.ndarray) -> np.ndarray:
    """The get-up policy's root target (N,3), fixed when getting up starts: standing
    pelvis height above a point just ahead of the feet along the seat's facing."""
    feet = bs.pos[:, H.FOOT_BODY_IDS, :2].mean(axis=1)
    f = facing_xy / np.linalg.norm(facing_xy, axis=1, keepdims=True)
    xy = feet + GETUP_STEP_FORWARD * f
    return np.concatenate([xy, np.full((xy.shape[0], 1), H.STAND_ROOT_HEIGHT)], axis=1)
