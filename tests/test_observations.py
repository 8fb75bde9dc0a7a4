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
