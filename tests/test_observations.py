"""The numpy forward kinematics behind every observation agrees with MuJoCo's."""
import mujoco
import numpy as np

from simulation import humanoid as H
from simulation import observations as O


def _random_states(model, n, seed=0):
    rng = np.random.default_rng(seed)
    data = mujoco.MjData(model)
    out = []
    for _ in range(n):
        q = H.standing_qpos(*rng.uniform(-2, 2, 2), rng.uniform(-np.pi, np.pi))
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
        q[7:] = rng.uniform(H.JOINT_LOWER, H.JOINT_UPPER)
        v = rng.normal(size=model.nv) * 2.0
        data.qpos[:] = q
        data.qvel[:] = v
        mujoco.mj_forward(model, data)
        lin = np.zeros((H.NUM_BODIES, 3))
        ang = np.zeros((H.NUM_BODIES, 3))
        for b in range(H.NUM_BODIES):
            vel6 = np.zeros(6)
            mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, b + 1, vel6, 0)
            # MuJoCo reports a body's velocity at its centre of mass; move it to the origin.
            ang[b] = vel6[:3]
            lin[b] = vel6[3:] + np.cross(vel6[:3], data.xpos[b + 1] - data.xipos[b + 1])
        out.append((q, v, data.xpos[1:].copy(), data.xmat[1:].reshape(-1, 3, 3).copy(), lin, ang))
    return out


def test_body_states_match_mujoco():
    model = H.build_model()
    states = _random_states(model, 16)
    qpos = np.stack([s[0] for s in states])
    qvel = np.stack([s[1] for s in states])
    bs = O.body_states(qpos, qvel)
    np.testing.assert_allclose(bs.pos, np.stack([s[2] for s in states]), atol=1e-9)
    np.testing.assert_allclose(bs.rot, np.stack([s[3] for s in states]), atol=1e-9)
    np.testing.assert_allclose(bs.linvel, np.stack([s[4] for s in states]), atol=1e-8)
    np.testing.assert_allclose(bs.angvel, np.stack([s[5] for s in states]), atol=1e-8)


def test_observation_sizes_and_heading_invariance():
    q = np.stack([H.standing_qpos(0, 0, 0.0), H.standing_qpos(3.0, -1.0, 1.2)])
    v = np.zeros((2, H.QVEL_SIZE))
    v[:, 0] = 1.0
    v[1, 0:2] = [np.cos(1.2), np.sin(1.2)]  # same walk, turned with the character
    bs = O.body_states(q, v)
    s = O.character_state(bs)
    a = O.amp_frame(bs, q, v)
    assert s.shape == (2, O.CHARACTER_STATE_DIM) == (2, 223)
    assert a.shape == (2, O.AMP_FRAME_DIM)
    np.testing.assert_allclose(s[0], s[1], atol=1e-9)
    np.testing.assert_allclose(a[0], a[1], atol=1e-9)
    pts0 = np.stack([np.arange(1, 11) * 0.1, np.zeros(10)], 1)
    rot = np.array([[np.cos(1.2), -np.sin(1.2)], [np.sin(1.2), np.cos(1.2)]])
    pts1 = pts0 @ rot.T + [3.0, -1.0]
    g = O.follow_goal(bs, np.stack([pts0, pts1]))
    np.testing.assert_allclose(g[0], g[1], atol=1e-9)


def test_quaternion_round_trip():
    rng = np.random.default_rng(1)
    q = rng.normal(size=(100, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q *= np.where(q[:, :1] < 0, -1, 1)
    np.testing.assert_allclose(O.mat_to_quat(O.quat_to_mat(q)), q, atol=1e-9)


def _random_body_states(n, seed=2):
    rng = np.random.default_rng(seed)
    q = np.stack([H.standing_qpos(*rng.uniform(-3, 3, 2), rng.uniform(-np.pi, np.pi)) for _ in range(n)])
    quat = rng.normal(size=(n, 4))
    q[:, 3:7] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
    q[:, 7:] = rng.uniform(H.JOINT_LOWER, H.JOINT_UPPER, (n, H.NUM_DOF))
    return O.body_states(q, rng.normal(size=(n, H.QVEL_SIZE)) * 2.0)


def _rows(bs, i):
    return O.BodyStates(bs.pos[i:i + 1], bs.rot[i:i + 1], bs.linvel[i:i + 1], bs.angvel[i:i + 1])


def _character_state_before_issue_25(bs):
    """character_state as it was computed before it rotated all its vectors at once
    (the reference: what the shipped policies were trained on)."""
    n = bs.pos.shape[0]
    hinv = O.yaw_matrix_inv(O.heading_yaw(bs.rot[:, 0]))
    root = bs.pos[:, 0]
    rel = np.einsum("nij,n...j->n...i", hinv, bs.pos[:, 1:] - root[:, None])
    rots = np.einsum("nij,nbjk->nbik", hinv, bs.rot)
    return np.concatenate([root[:, 2:3], rel.reshape(n, -1), O.rot6d(rots).reshape(n, -1),
                           np.einsum("nij,n...j->n...i", hinv, bs.linvel).reshape(n, -1),
                           np.einsum("nij,n...j->n...i", hinv, bs.angvel).reshape(n, -1)], axis=1)


# The rotations into the heading frame are batched matmuls since session 20 (einsum
# before): the same numbers to the last bit or two (the shipped policies were trained
# on the einsum ones), and a row of one bit-identical to that row of a batch.
ROUNDING = 1e-12


def test_character_state_matches_the_earlier_computation_and_a_row_its_batch():
    bs = _random_body_states(512)
    want = _character_state_before_issue_25(bs)
    batch = O.character_state(bs)  # training's batches
    np.testing.assert_allclose(batch, want, rtol=0, atol=ROUNDING)
    assert O.character_state(bs, hinv=O.heading_inverse(bs)).tobytes() == batch.tobytes()
    for i in range(0, 512, 37):  # the worker's rows of one
        assert O.character_state(_rows(bs, i)).tobytes() == batch[i:i + 1].tobytes()


def _object_goal_before_issue_25(bs, obj_pos, obj_yaw, corners, target):
    """object_goal as it was computed before it rotated its ten points at once."""
    n = obj_pos.shape[0]
    yaw = O.heading_yaw(bs.rot[:, 0])
    hinv = O.yaw_matrix_inv(yaw)
    root = bs.pos[:, 0]
    rel_yaw = obj_yaw - yaw
    to_heading = lambda v: np.einsum("nij,n...j->n...i", hinv, v)  # noqa: E731
    return np.concatenate([to_heading(obj_pos - root), O.rot6d(O.yaw_matrix_inv(-rel_yaw)),
                           np.stack([np.cos(rel_yaw), np.sin(rel_yaw)], axis=1),
                           to_heading(corners - root[:, None]).reshape(n, -1), to_heading(target - root)], axis=1)


def test_goal_features_match_the_earlier_computation_and_a_row_its_batch():
    n = 256
    bs = _random_body_states(n, seed=3)
    rng = np.random.default_rng(4)
    obj_pos, obj_yaw = rng.uniform(-3, 3, (n, 3)), rng.uniform(-np.pi, np.pi, n)
    corners, target = rng.uniform(-3, 3, (n, 8, 3)), rng.uniform(-3, 3, (n, 3))
    want = _object_goal_before_issue_25(bs, obj_pos, obj_yaw, corners, target)
    got = O.object_goal(bs, obj_pos, obj_yaw, corners, target)
    assert got.shape == (n, O.OBJECT_GOAL_DIM)
    np.testing.assert_allclose(got, want, rtol=0, atol=ROUNDING)
    hinv = O.heading_inverse(bs)
    assert O.object_goal(bs, obj_pos, obj_yaw, corners, target, hinv=hinv).tobytes() == got.tobytes()
    for i in range(0, n, 29):
        one = O.object_goal(_rows(bs, i), obj_pos[i:i + 1], obj_yaw[i:i + 1], corners[i:i + 1], target[i:i + 1])
        assert one.tobytes() == got[i:i + 1].tobytes()
    future = rng.uniform(-3, 3, (n, O.FOLLOW_POINTS, 2))
    follow = O.follow_goal(bs, future)
    rel = future - bs.pos[:, None, 0, :2]
    np.testing.assert_allclose(follow, np.einsum("nij,ntj->nti", hinv[:, :2, :2], rel).reshape(n, -1),
                               rtol=0, atol=ROUNDING)
    assert O.follow_goal(bs, future, hinv=hinv).tobytes() == follow.tobytes()
    assert O.follow_goal(_rows(bs, 5), future[5:6], hinv=hinv[5:6]).tobytes() == follow[5:6].tobytes()
