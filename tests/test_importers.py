"""Mocap importers: BVH and SMPL-X npz, on small files the tests write themselves."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from simulation import humanoid as H
from simulation.motion import Motion, lowest_point
from simulation.observations import body_states
from training.motions import generate as G
from training.motions import importers as I
from training.motions.build_library import check_clip


def _dof(name):
    return 7 + H.JOINT_NAMES.index(name)


def _key_positions(q):
    bs = body_states(q, np.zeros((len(q), H.QVEL_SIZE)))
    return bs.pos[:, H.KEY_BODY_IDS]  # hands and feet


def _bone_dir(q, body):
    bs = body_states(q[None], np.zeros((1, H.QVEL_SIZE)))
    return bs.rot[0, H.BODY_NAMES.index(body)] @ np.array(I.BONE_AXIS[body], float)


@pytest.fixture(scope="module")
def clips():
    # A walk (feet rolling, arms swinging) and a sit-down (hips flexed past 90 deg).
    return [G.walk_start_stop(lengths=(0.3, 0.5, 0.55, 0.4)), G.get_up(0.42, step_away=False)]


# -- BVH ----------------------------------------------------------------------


def test_bvh_round_trip(clips, tmp_path):
    for m in clips:
        path = tmp_path / f"{m.name}.bvh"
        path.write_text(I.motion_to_bvh(m, units=100.0))  # centimetres, T-pose rest, Y up
        bvh = I.load_bvh(path)
        assert bvh.num_frames == m.num_frames and abs(bvh.fps - 30.0) < 1e-3
        assert bvh.joints[0].name == "Hips" and "LeftShoulder" in [j.name for j in bvh.joints]
        for lock in (False, True):
            back = I.import_bvh(path, lock=lock)
            assert back.num_frames == m.num_frames and back.fps == 30.0
            err = np.linalg.norm(_key_positions(back.qpos) - _key_positions(m.qpos), axis=-1)
            assert err.max() < 0.02, (m.name, lock, err.max())
            assert abs(lowest_point(back.qpos).min()) < 1e-3
            assert np.all(back.qpos[:, 7:] >= H.JOINT_LOWER - 1e-9)
            assert np.all(back.qpos[:, 7:] <= H.JOINT_UPPER + 1e-9)
        assert check_clip(back) == []


def test_bvh_at_other_rates_and_without_t_pose(clips):
    m = clips[0]
    fast = Motion(m.name, 60.0, np.repeat(m.qpos, 2, axis=0)[:-1])  # same motion at 60 fps
    back = I.bvh_to_motion(I.parse_bvh(I.motion_to_bvh(fast, units=1.0, tpose=False)), lock=False)
    assert back.fps == 30.0 and abs(back.num_frames - m.num_frames) <= 1
    n = min(back.num_frames, m.num_frames)
    err = np.linalg.norm(_key_positions(back.qpos[:n]) - _key_positions(m.qpos[:n]), axis=-1)
    assert err.max() < 0.02


# A CMU-style hierarchy written by hand (inches, Y up, facing +z, extra joints our
# character lacks: hip joints, lower back, two spine joints, two neck joints,
# collars, toes), with proportions unlike ours.
CMU_BVH = """HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT LHipJoint
  {
    OFFSET 0 0 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT LeftUpLeg
    {
      OFFSET 3.6 -1.8 0.6
      CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT LeftLeg
      {
        OFFSET 0 -17.5 0
        CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT LeftFoot
        {
          OFFSET 0 -17.0 0
          CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT LeftToeBase
          {
            OFFSET 0 -1.2 5.0
            CHANNELS 3 Zrotation Yrotation Xrotation
            End Site
            {
              OFFSET 0 0 1.5
            }
          }
        }
      }
    }
  }
  JOINT RHipJoint
  {
    OFFSET 0 0 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT RightUpLeg
    {
      OFFSET -3.6 -1.8 0.6
      CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT RightLeg
      {
        OFFSET 0 -17.5 0
        CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT RightFoot
        {
          OFFSET 0 -17.0 0
          CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT RightToeBase
          {
            OFFSET 0 -1.2 5.0
            CHANNELS 3 Zrotation Yrotation Xrotation
            End Site
            {
              OFFSET 0 0 1.5
            }
          }
        }
      }
    }
  }
  JOINT LowerBack
  {
    OFFSET 0 2.0 -0.5
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT Spine
    {
      OFFSET 0 4.5 0
      CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT Spine1
      {
        OFFSET 0 4.5 0
        CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT Neck
        {
          OFFSET 0 4.0 0
          CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT Neck1
          {
            OFFSET 0 1.8 0
            CHANNELS 3 Zrotation Yrotation Xrotation
            JOINT Head
            {
              OFFSET 0 1.8 0
              CHANNELS 3 Zrotation Yrotation Xrotation
              End Site
              {
                OFFSET 0 3.5 0
              }
            }
          }
        }
        JOINT LeftShoulder
        {
          OFFSET 1.0 3.2 0
          CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT LeftArm
          {
            OFFSET 5.5 0 0
            CHANNELS 3 Zrotation Yrotation Xrotation
            JOINT LeftForeArm
            {
              OFFSET 11.0 0 0
              CHANNELS 3 Zrotation Yrotation Xrotation
              JOINT LeftHand
              {
                OFFSET 9.5 0 0
                CHANNELS 3 Zrotation Yrotation Xrotation
                End Site
                {
                  OFFSET 2.0 0 0
                }
              }
            }
          }
        }
        JOINT RightShoulder
        {
          OFFSET -1.0 3.2 0
          CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT RightArm
          {
            OFFSET -5.5 0 0
            CHANNELS 3 Zrotation Yrotation Xrotation
            JOINT RightForeArm
            {
              OFFSET -11.0 0 0
              CHANNELS 3 Zrotation Yrotation Xrotation
              JOINT RightHand
              {
                OFFSET -9.5 0 0
                CHANNELS 3 Zrotation Yrotation Xrotation
                End Site
                {
                  OFFSET -2.0 0 0
                }
              }
            }
          }
        }
      }
    }
  }
}
MOTION
Frames: 4
Frame Time: 0.0083333
"""
_CHANNELS = [("Hips", 6)] + [(n, 3) for n in (
    "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RHipJoint", "RightUpLeg",
    "RightLeg", "RightFoot", "RightToeBase", "LowerBack", "Spine", "Spine1", "Neck", "Neck1",
    "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "RightShoulder", "RightArm",
    "RightForeArm", "RightHand")]


def _cmu_frame(**rot):
    """One frame: joint -> (z, y, x) degrees; Hips also takes 'pos'."""
    row = []
    for name, n in _CHANNELS:
        if n == 6:
            row += list(rot.get("pos", (0.0, 36.0, 0.0)))
        row += list(rot.get(name, (0.0, 0.0, 0.0)))
    return " ".join(f"{v:g}" for v in row)


def test_cmu_style_file_maps_onto_our_joints():
    frames = [
        _cmu_frame(),  # the T-pose
        _cmu_frame(LeftLeg=(0, 0, 90)),  # left knee bent 90 deg (about the left axis)
        _cmu_frame(Hips=(0, 90, 0)),  # turned 90 deg to the left (about up)
        _cmu_frame(LeftShoulder=(-20, 0, 0), LeftArm=(-70, 0, 0), pos=(0.0, 36.0, 10.0)),
    ]
    bvh = I.parse_bvh(CMU_BVH + "\n".join(frames) + "\n")
    assert len(bvh.joints) == 25 and abs(bvh.fps - 120.0) < 0.01
    jm = I.bvh_joint_map(bvh)
    assert bvh.joints[jm["torso"]].name == "Spine1" and bvh.joints[jm["left_upper_arm"]].name == "LeftArm"
    # Keep every source frame (120 fps out) to look at each pose.
    m = I.bvh_to_motion(bvh, fps=120.0, lock=False)
    q = m.qpos
    assert m.num_frames == 4
    # T-pose: arms straight out to the sides, legs straight, facing +x.
    np.testing.assert_allclose(_bone_dir(q[0], "left_upper_arm"), [0, 1, 0], atol=1e-6)
    np.testing.assert_allclose(_bone_dir(q[0], "right_lower_arm"), [0, -1, 0], atol=1e-6)
    np.testing.assert_allclose(_bone_dir(q[0], "left_shin"), [0, 0, -1], atol=1e-6)
    np.testing.assert_allclose(_bone_dir(q[0], "left_foot"), [1, 0, 0], atol=1e-6)
    np.testing.assert_allclose(q[0, 3:7], [1, 0, 0, 0], atol=1e-6)
    assert abs(math.degrees(q[1, _dof("left_knee")]) - 90) < 1e-4
    assert abs(q[1, _dof("right_knee")]) < 1e-6
    yaw = 2 * math.atan2(q[2, 6], q[2, 3])
    assert abs(math.degrees(yaw) - 90) < 1e-4
    # Collar + arm both lowered the left arm (90 deg in all): it hangs down.
    np.testing.assert_allclose(_bone_dir(q[3], "left_upper_arm"), [0, 0, -1], atol=1e-6)
    # Root travel scales by the leg-length ratio; BVH +z is our +x.
    leg_bvh = 17.5 + 17.0
    scale = m.meta["scale"]
    assert abs(scale - I._LEG / leg_bvh) < 1e-9
    assert abs((q[3, 0] - q[0, 0]) - 10.0 * scale) < 1e-6
    assert abs(lowest_point(q).min()) < 1e-9


# -- SMPL-X -------------------------------------------------------------------


def test_smplx_round_trip(clips, tmp_path):
    for m in clips:
        for layout in ("amass", "split"):
            data = I.motion_to_smplx(m, layout=layout)
            path = tmp_path / f"{m.name}_{layout}.npz"
            np.savez(path, **data)
            back = I.import_smplx(path, lock=True)
            assert back.num_frames == m.num_frames
            err = np.linalg.norm(_key_positions(back.qpos) - _key_positions(m.qpos), axis=-1)
            assert err.max() < 0.02, (m.name, layout, err.max())
        assert check_clip(back) == []


def test_smplx_amass_conventions():
    t = 4
    c = I._C_SMPL
    poses = np.zeros((t, 156))  # SMPL-H layout: only the first 66 numbers are used
    poses[:, 0:3] = Rotation.from_matrix(c).as_rotvec()  # canonical (Y up, +z ahead) -> Z up, +x ahead
    lk = 3 * I.SMPL_JOINTS.index("left_knee")
    le = 3 * I.SMPL_JOINTS.index("left_elbow")
    poses[1, lk:lk + 3] = (math.pi / 2, 0, 0)  # knee flexion: about the body's left axis
    poses[2, le:le + 3] = (0, -math.pi / 2, 0)  # left forearm swung forward
    yaw = Rotation.from_euler("z", 90, degrees=True).as_matrix()
    poses[3, 0:3] = Rotation.from_matrix(yaw @ c).as_rotvec()  # turned left
    trans = np.zeros((t, 3))
    trans[:, 0] = [0.0, 0.0, 0.0, 0.4]
    data = {"poses": poses, "trans": trans, "mocap_framerate": np.array(120.0)}
    m = I.smplx_to_motion(data, fps=120.0, lock=False)
    q = m.qpos
    np.testing.assert_allclose(q[0, 3:7], [1, 0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(_bone_dir(q[0], "left_upper_arm"), [0, 1, 0], atol=1e-9)
    np.testing.assert_allclose(_bone_dir(q[0], "right_upper_arm"), [0, -1, 0], atol=1e-9)
    assert abs(math.degrees(q[1, _dof("left_knee")]) - 90) < 1e-6
    np.testing.assert_allclose(_bone_dir(q[2], "left_lower_arm"), [1, 0, 0], atol=1e-9)
    assert abs(math.degrees(2 * math.atan2(q[3, 6], q[3, 3])) - 90) < 1e-6
    assert abs(q[3, 0] - 0.4 * I._LEG / I.SMPL_LEG_LENGTH) < 1e-9
    # Y-up data (raw SMPL / SAMP exports): the same poses with the world turned.
    data_y = dict(data, poses=poses.copy())
    data_y["poses"][:, 0:3] = 0.0
    data_y["trans"] = trans @ c  # world vectors in the Y-up frame
    my = I.smplx_to_motion(data_y, up="y", fps=120.0, lock=False)
    np.testing.assert_allclose(my.qpos[:3, 3:7], q[:3, 3:7], atol=1e-9)
    np.testing.assert_allclose(my.qpos[:3, 7:], q[:3, 7:], atol=1e-9)


def test_smplx_needs_a_frame_rate_and_pose():
    with pytest.raises(ValueError, match="frame rate"):
        I.smplx_to_motion({"poses": np.zeros((2, 66)), "trans": np.zeros((2, 3))})
    with pytest.raises(ValueError, match="poses"):
        I.smplx_to_motion({"trans": np.zeros((2, 3)), "mocap_framerate": 30})
