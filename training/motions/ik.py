"""Inverse kinematics on the character's MuJoCo model.

One frame: given targets for the pelvis (position + orientation), the feet (ankle
position + orientation, so soles can be held flat), the hands (positions) and the
head's facing direction, plus a posture prior over the 28 hinges, find qpos.

Method: weighted damped least squares (Levenberg-Marquardt) on MuJoCo's body
Jacobians (`mj_jacBody`), iterated to convergence. Each step minimises

    sum_k w_k |J_k dq - e_k|^2 + lambda |dq|^2 + sum_i mu_i (q_i + dq_i - p_i)^2

where e_k are the task errors (position metres, orientation radians) and p the
posture prior. The feet carry by far the largest weight and the prior a tiny one,
so planted feet land within a fraction of a millimetre while the prior settles the
redundant directions (knee and elbow swivel, how the spine shares a lean). Hinges
are clipped to their ranges after every step. Sequences are warm started frame to
frame, which keeps the solution on one branch and the motion smooth.

When the pelvis target is "fixed" (the default) the root is written straight from
the target and only the hinges are solved; otherwise the root is one more 6-DoF
unknown pulled towards the pelvis target with `pelvis_weight`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from simulation import humanoid as H
from simulation.observations import mat_to_quat, quat_to_mat

SIDES = ("right", "left")
FOOT_BOX = H.BODIES[H.BODY_NAMES.index("right_foot")].geoms[0]
# Foot frame geometry: the ankle (the foot body's origin) sits ANKLE_HEIGHT above a
# flat sole; the sole runs from HEEL_X to TOE_X along the foot's x axis.
ANKLE_HEIGHT = -(FOOT_BOX.pos[2] - FOOT_BOX.size[2])  # 0.05
TOE_X = FOOT_BOX.pos[0] + FOOT_BOX.size[0]  # 0.1335
HEEL_X = FOOT_BOX.pos[0] - FOOT_BOX.size[0]  # -0.0435
FOOT_HALF_WIDTH = FOOT_BOX.size[1]
THIGH_LEN = -H.BODY_OFFSETS[H.BODY_NAMES.index("right_shin")][2]
SHIN_LEN = -H.BODY_OFFSETS[H.BODY_NAMES.index("right_foot")][2]
LEG_LEN = THIGH_LEN + SHIN_LEN
HIP_Y = abs(H.BODY_OFFSETS[H.BODY_NAMES.index("left_thigh")][1])


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def ypr_matrix(yaw: float, pitch: float = 0.0, roll: float = 0.0) -> np.ndarray:
    """Rz(yaw) Ry(pitch) Rx(roll): heading, then forward lean (+pitch tips +z towards
    +x), then sideways tilt (+roll tips +z towards -y)."""
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def foot_pose(x: float, y: float, yaw: float, pitch: float = 0.0, lift: float = 0.0
              ) -> tuple[np.ndarray, np.ndarray]:
    """Ankle position and foot rotation for a foot on the floor at ankle-xy (x, y)
    pointing at `yaw`. `pitch` > 0 raises the heel by rolling over the toe edge,
    < 0 raises the toes by rolling over the heel edge (the edge on the floor stays
    put); `lift` raises the whole foot."""
    rz = rot_z(yaw)
    rot = rz @ rot_y(pitch)
    ankle_flat = np.array([0.0, 0.0, ANKLE_HEIGHT])
    if pitch != 0.0:
        pivot = np.array([TOE_X if pitch > 0 else HEEL_X, 0.0, 0.0])  # sole edge, ankle at 0.05
        local = pivot + rot_y(pitch) @ (ankle_flat - pivot)
    else:
        local = ankle_flat
    pos = np.array([x, y, lift]) + rz @ local
    return pos, rot


@dataclass
class Targets:
    """What one frame should achieve. Any field may be left None."""

    pelvis_pos: np.ndarray | None = None
    pelvis_rot: np.ndarray | None = None  # (3,3) world rotation of the pelvis
    feet: dict = field(default_factory=dict)  # side -> (ankle pos (3,), rot (3,3))
    hands: dict = field(default_factory=dict)  # side -> hand centre (3,)
    head_dir: np.ndarray | None = None  # world direction for the head's +x (facing)
    posture: np.ndarray | None = None  # (28,) prior hinge angles
    posture_weight: np.ndarray | None = None  # (28,) per-hinge prior weights
    hand_weight: float | dict | None = None  # overrides the solver's hand weight


def default_posture_weight() -> np.ndarray:
    """Small everywhere; the spine and neck a little stiffer, so a commanded lean is
    kept and the arms reach with the shoulders and elbows."""
    w = np.full(H.NUM_DOF, 2e-4)
    for i, name in enumerate(H.JOINT_NAMES):
        if name.startswith("abdomen"):
            w[i] = 2e-2
        elif name.startswith("neck"):
            w[i] = 2e-3
    return w


@dataclass
class IKInfo:
    iterations: int
    foot_pos_err: float  # worst foot position error, m
    foot_rot_err: float  # worst foot orientation error, rad
    hand_err: float
    head_err: float


class IKSolver:
    def __init__(self, model=None, foot_pos_weight: float = 1.0, foot_rot_weight: float = 0.3,
                 hand_weight: float = 0.3, head_weight: float = 0.02, pelvis_weight: float = 1.0,
                 damping: float = 1e-5, max_step: float = 0.25):
        import mujoco

        self._mj = mujoco
        self.model = model if model is not None else H.build_model()
        self.data = mujoco.MjData(self.model)
        self.foot_pos_weight = foot_pos_weight
        self.foot_rot_weight = foot_rot_weight
        self.hand_weight = hand_weight
        self.head_weight = head_weight
        self.pelvis_weight = pelvis_weight
        self.damping = damping
        self.max_step = max_step
        self.nv = self.model.nv
        bid = {n: mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, n) for n in H.BODY_NAMES}
        self.body_id = bid
        self.lower = H.JOINT_LOWER
        self.upper = H.JOINT_UPPER
        # 0 on the leg hinges, 1 elsewhere: the final steps drop the prior on the legs only.
        self._leg_free = np.array([0.0 if n.split("_")[1] in ("hip", "knee", "ankle") else 1.0
                                   for n in H.JOINT_NAMES])
        self._jacp = np.zeros((3, self.nv))
        self._jacr = np.zeros((3, self.nv))

    # -- helpers -----------------------------------------------------------
    def _forward(self, q: np.ndarray) -> None:
        self.data.qpos[:] = q
        self._mj.mj_kinematics(self.model, self.data)
        self._mj.mj_comPos(self.model, self.data)

    def _jac(self, body: str) -> tuple[np.ndarray, np.ndarray]:
        self._mj.mj_jacBody(self.model, self.data, self._jacp, self._jacr, self.body_id[body])
        return self._jacp.copy(), self._jacr.copy()

    def _rot_err(self, r_target: np.ndarray, r_cur: np.ndarray) -> np.ndarray:
        q = np.zeros(4)
        self._mj.mju_mat2Quat(q, (r_target @ r_cur.T).reshape(-1))
        v = np.zeros(3)
        self._mj.mju_quat2Vel(v, q, 1.0)
        return v

    def body_pose(self, q: np.ndarray, body: str) -> tuple[np.ndarray, np.ndarray]:
        self._forward(q)
        b = self.body_id[body]
        return self.data.xpos[b].copy(), self.data.xmat[b].reshape(3, 3).copy()

    def com(self, q: np.ndarray) -> np.ndarray:
        """Whole-body centre of mass."""
        self._forward(q)
        return self.data.subtree_com[self.body_id["pelvis"]].copy()

    def _init_knee(self, q: np.ndarray, side: str, ankle: np.ndarray) -> None:
        """Set the knee straight from the hip-ankle distance (law of cosines): the only
        thing the knee changes, so the iterations start on the right leg length and
        never sit in the straight-knee singularity."""
        r = quat_to_mat(q[3:7])
        hip = q[0:3] + r @ H.BODY_OFFSETS[H.BODY_NAMES.index(f"{side}_thigh")]
        d = float(np.linalg.norm(ankle - hip))
        c = (THIGH_LEN ** 2 + SHIN_LEN ** 2 - d * d) / (2 * THIGH_LEN * SHIN_LEN)
        knee = math.pi - math.acos(min(1.0, max(-1.0, c)))
        k = 7 + H.JOINT_NAMES.index(f"{side}_knee")
        q[k] = min(max(knee, self.lower[k - 7]), self.upper[k - 7])

    # -- one frame ---------------------------------------------------------
    def solve(self, q_init: np.ndarray, t: Targets, fixed_root: bool = True, max_iters: int = 40,
              tol: float = 2e-4) -> tuple[np.ndarray, IKInfo]:
        q = np.array(q_init, dtype=np.float64)
        if fixed_root:
            if t.pelvis_pos is not None:
                q[0:3] = t.pelvis_pos
            if t.pelvis_rot is not None:
                q[3:7] = mat_to_quat(t.pelvis_rot)
        posture = t.posture if t.posture is not None else q[7:].copy()
        pw = t.posture_weight if t.posture_weight is not None else default_posture_weight()
        hand_w = self.hand_weight if t.hand_weight is None else t.hand_weight
        for side, (pos, _rot) in t.feet.items():
            self._init_knee(q, side, np.asarray(pos))
        first = 6 if fixed_root else 0
        n = self.nv - first
        info = IKInfo(0, 0.0, 0.0, 0.0, 0.0)
        polish = False
        for it in range(max_iters + 1):
            self._forward(q)
            a = np.zeros((n, n))
            b = np.zeros(n)
            fpe = fre = he = hd = 0.0
            for side, (pos, rot) in t.feet.items():
                bname = f"{side}_foot"
                jp, jr = self._jac(bname)
                bi = self.body_id[bname]
                ep = np.asarray(pos) - self.data.xpos[bi]
                er = self._rot_err(np.asarray(rot), self.data.xmat[bi].reshape(3, 3))
                fpe, fre = max(fpe, float(np.linalg.norm(ep))), max(fre, float(np.linalg.norm(er)))
                jp, jr = jp[:, first:], jr[:, first:]
                a += self.foot_pos_weight * jp.T @ jp + self.foot_rot_weight * jr.T @ jr
                b += self.foot_pos_weight * jp.T @ ep + self.foot_rot_weight * jr.T @ er
            for side, pos in t.hands.items():
                w = hand_w[side] if isinstance(hand_w, dict) else hand_w
                bname = f"{side}_hand"
                jp, _ = self._jac(bname)
                ep = np.asarray(pos) - self.data.xpos[self.body_id[bname]]
                he = max(he, float(np.linalg.norm(ep)))
                jp = jp[:, first:]
                a += w * jp.T @ jp
                b += w * jp.T @ ep
            if t.head_dir is not None:
                _, jr = self._jac("head")
                d = self.data.xmat[self.body_id["head"]].reshape(3, 3)[:, 0]
                want = np.asarray(t.head_dir, float)
                want = want / np.linalg.norm(want)
                ed = want - d
                hd = float(np.linalg.norm(ed))
                skew = np.array([[0, -d[2], d[1]], [d[2], 0, -d[0]], [-d[1], d[0], 0]])
                jd = (-skew @ jr)[:, first:]
                a += self.head_weight * jd.T @ jd
                b += self.head_weight * jd.T @ ed
            if not fixed_root:
                jp, jr = self._jac("pelvis")
                if t.pelvis_pos is not None:
                    ep = np.asarray(t.pelvis_pos) - self.data.xpos[self.body_id["pelvis"]]
                    a += self.pelvis_weight * jp.T @ jp
                    b += self.pelvis_weight * jp.T @ ep
                if t.pelvis_rot is not None:
                    er = self._rot_err(np.asarray(t.pelvis_rot),
                                       self.data.xmat[self.body_id["pelvis"]].reshape(3, 3))
                    a += self.pelvis_weight * jr.T @ jr
                    b += self.pelvis_weight * jr.T @ er
            info = IKInfo(it, fpe, fre, he, hd)
            gap = posture - q[7:]
            if it == max_iters:
                break
            hinge = slice(n - H.NUM_DOF, n)
            w_post = pw * self._leg_free if polish else pw
            a[hinge, hinge] += np.diag(w_post)
            b[hinge] += w_post * gap
            a += self.damping * np.eye(n)
            dq = np.linalg.solve(a, b)
            # Active set: hinges resting on a limit that the step pushes further out
            # are held, and the step is solved again without them.
            for _ in range(3):
                qh = q[7:] + dq[hinge]
                out = ((qh < self.lower) & (q[7:] <= self.lower + 1e-9)) | \
                      ((qh > self.upper) & (q[7:] >= self.upper - 1e-9))
                if not out.any():
                    break
                idx = np.flatnonzero(out) + (n - H.NUM_DOF)
                a[idx, :] = 0.0
                a[:, idx] = 0.0
                a[idx, idx] = 1.0
                b[idx] = 0.0
                dq = np.linalg.solve(a, b)
            step = float(np.abs(dq).max())
            if step > self.max_step:
                dq *= self.max_step / step
            before = q[7:].copy()
            if fixed_root:
                q[7:] += dq
            else:
                v = dq.copy()
                self._mj.mj_integratePos(self.model, q, v, 1.0)
            q[7:] = np.clip(q[7:], self.lower, self.upper)
            step = float(np.abs(q[7:] - before).max())
            if not fixed_root:
                step = max(step, float(np.abs(dq[:6]).max()))
            if step < tol * 0.05 or it >= max_iters // 2:
                if polish and fpe < 0.2 * tol and step < tol * 0.05:
                    break
                # Converged with the prior: a few prior-free steps remove its small
                # pull on the feet (a minimum-norm move within the chains).
                polish = True
        return q, info

    # -- sequences ---------------------------------------------------------
    def solve_sequence(self, frames: list[Targets], q0: np.ndarray | None = None,
                       fixed_root: bool = True, **kw) -> tuple[np.ndarray, list[IKInfo]]:
        """Solve frame after frame, each warm started from the previous solution."""
        q = H.standing_qpos() if q0 is None else np.array(q0, float)
        out = np.empty((len(frames), H.QPOS_SIZE))
        infos = []
        for i, t in enumerate(frames):
            q, info = self.solve(q, t, fixed_root=fixed_root, **kw)
            out[i] = q
            infos.append(info)
        return out, infos


def quat_from_matrix(r: np.ndarray) -> np.ndarray:
    return mat_to_quat(r)


def matrix_from_quat(q: np.ndarray) -> np.ndarray:
    return quat_to_mat(q)


_SOLE_CORNERS = np.array([[sx, sy, -1.0] for sx in (-1, 1) for sy in (-1, 1)])


def sole_corners(qpos: np.ndarray) -> dict[str, np.ndarray]:
    """World positions (T, 4, 3) of each foot's four sole corners."""
    from simulation.observations import body_states

    bs = body_states(qpos, np.zeros((len(qpos), H.QVEL_SIZE)))
    out = {}
    for side in SIDES:
        fid = H.BODY_NAMES.index(f"{side}_foot")
        g = H.BODIES[fid].geoms[0]
        local = np.array(g.pos) + _SOLE_CORNERS * np.array(g.size)
        out[side] = bs.pos[:, fid, None] + np.einsum("nij,kj->nki", bs.rot[:, fid], local)
    return out


def lock_feet(qpos: np.ndarray, solver: IKSolver | None = None, contact_height: float = 0.006,
              release_frames: int = 6) -> np.ndarray:
    """Foot-skate cleanup: pin every sole corner that touches the floor (within
    `contact_height`) where it first touched, by shifting its foot horizontally and
    re-solving the legs by IK (root, spine and arms untouched). A foot rolling over
    its toe or heel keeps its roll: only the drift of the corners in contact is
    cancelled. After contact the correction fades out over `release_frames`."""
    from simulation.observations import body_states

    qpos = np.asarray(qpos, float)
    t = len(qpos)
    corners = sole_corners(qpos)
    corr = {}
    for side in SIDES:
        c = corners[side]
        on = c[:, :, 2] < contact_height
        lock = np.full((4, 2), np.nan)
        cur = np.zeros(2)
        last_on, held = -10 ** 9, np.zeros(2)
        out = np.zeros((t, 2))
        for f in range(t):
            ks = np.flatnonzero(on[f])
            if len(ks):
                for k in range(4):
                    if not on[f, k]:
                        lock[k] = np.nan
                    elif np.isnan(lock[k, 0]):
                        lock[k] = c[f, k, :2] + cur
                cur = np.mean([lock[k] - c[f, k, :2] for k in ks], axis=0)
                last_on, held = f, cur.copy()
            else:
                lock[:] = np.nan
                d = f - last_on
                w = 1.0 - min(1.0, d / release_frames)
                cur = held * (w * w * (3 - 2 * w))
            out[f] = cur
        corr[side] = out
    if all(np.abs(v).max() < 1e-5 for v in corr.values()):
        return qpos.copy()
    s = solver if solver is not None else IKSolver()
    bs = body_states(qpos, np.zeros((t, H.QVEL_SIZE)))
    out = qpos.copy()
    for f in range(t):
        if max(np.abs(corr[side][f]).max() for side in SIDES) < 1e-5:
            continue
        feet = {}
        for side in SIDES:
            fid = H.BODY_NAMES.index(f"{side}_foot")
            pos = bs.pos[f, fid].copy()
            pos[:2] += corr[side][f]
            feet[side] = (pos, bs.rot[f, fid])
        w = np.full(H.NUM_DOF, 1e-3)
        q, _ = s.solve(qpos[f], Targets(feet=feet, posture=qpos[f, 7:], posture_weight=w))
        out[f] = q
    return out
