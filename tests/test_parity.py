"""Training physics is serving physics.

The same piece of furniture is built through the training path (the sit task's env
model, stepped by the batched env's `mujoco.rollout`) and through the serving path
(the worker's scene model, stepped by `simulation.control.control_step`): the MJCF
is the same text once the training-only additions (slot pads and contact sensors,
which never touch the physics) are taken out, and 100 control steps of the same
actions from the same state give the same state to the bit.
"""
from __future__ import annotations

import re

import mujoco
import numpy as np
import pytest

from simulation import furniture as F
from simulation import humanoid as H
from simulation import scene_model as SM
from simulation import upholstered as U
from simulation.control import control_step
from services.schemas import Scene

PIECES = {
    "chair_with_arms": ("chair", dict(seat_height=0.45, seat_width=0.5, seat_depth=0.46, back_height=0.42,
                                      arm_height=0.22)),
    "round_stool": ("stool", dict(seat_height=0.6, seat_width=0.38, seat_depth=0.38, round_seat=True)),
    "sofa": ("sofa", dict(seat_height=0.4, seat_width=1.6, seat_depth=0.58, back_height=0.38,
                          arm_height=0.2)),
    # an upholstered piece reaches serving as a mesh object (simulation.upholstered.mesh_object)
    "corner_sofa_mesh": ("corner_sofa", dict(cushions=2, cushions_b=1, side="right", back_angle_deg=20.0,
                                             arm_style="rolled", seat_height=0.4)),
}


def _piece(kind: str, dims: dict):
    """(the piece, its scene object at the origin)."""
    if kind in U.FAMILIES:
        piece = U.build_piece(kind, dims)
        return piece, U.mesh_object(piece, "seat")
    return F.build_furniture(kind, F.FurnitureDims(**dims)), {
        "id": "seat", "kind": kind, "dims": dims, "pose": {"position": [0.0, 0.0, 0.0], "yaw_deg": 0.0}}


def _training_path(furn):
    from training.env import BatchedEnv
    from training.tasks.sit import SeatObject, SitTask

    task = SitTask(objects=[SeatObject.at_origin(furn)], penetration_penalty=1.0)
    xml = task.model_xml(task.objects[0])

    class OneObject:  # the env's physics only: no resets, goals or rewards are used
        goal_dim = 0

        def build_models(self, num_envs):
            return [mujoco.MjModel.from_xml_string(xml)] * num_envs

    return xml, BatchedEnv(OneObject(), motion_lib=None, num_envs=2, nthread=1)


def _serving_path(obj: dict):
    scene = Scene.model_validate({"character": {"position": [0.0, -1.0]}, "objects": [obj]})
    return SM.build_scene_model(scene, use_cache=False)


def _without_training_additions(xml: str) -> str:
    xml = re.sub(r'\n\s*<geom name="obj:seat:pad_[^\n]*', "", xml)
    xml = re.sub(r'\n\s*<contact geom2="[^\n]*', "", xml)
    xml = re.sub(r'\n\s*<sensor>\s*\n\s*</sensor>', "", xml)
    return re.sub(r'<mujoco model="[^"]*"', '<mujoco model="M"', xml)


@pytest.mark.parametrize("piece", sorted(PIECES))
def test_training_and_serving_build_the_same_mjcf_and_the_same_physics(piece, mesh_dirs):
    furn, obj = _piece(*PIECES[piece])
    train_xml, env = _training_path(furn)
    served = _serving_path(obj)
    assert "pad_" in train_xml and "<contact geom2=" in train_xml  # the additions are there to strip
    assert _without_training_additions(train_xml) == _without_training_additions(served.xml)

    # A start that meets the furniture: standing just in front of the seat, facing
    # away from it and moving back towards it, then noisy actions about the standing
    # pose (the body stumbles against and onto it).
    rng = np.random.default_rng(7)
    hold = np.clip(H.target_to_action(H.standing_qpos()[7:H.QPOS_SIZE]), -1.0, 1.0)
    q0 = H.standing_qpos(0.0, -0.45, -np.pi / 2)
    data = served.make_data()
    data.qpos[:H.QPOS_SIZE] = q0
    data.qvel[1] = 0.8  # m/s, backwards
    mujoco.mj_forward(served.model, data)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.zeros(mujoco.mj_stateSize(served.model, spec))
    mujoco.mj_getState(served.model, data, state, spec)
    physics = np.stack([state, state])
    touched = 0
    try:
        for _ in range(100):
            action = hold[None] + rng.normal(0.0, 0.3, (1, H.NUM_DOF))
            physics = env.physics_step(physics, np.repeat(action, 2, axis=0))
            control_step(served.model, data, action[0])
            touched += any(served.geom_object[c.geom1] >= 0 or served.geom_object[c.geom2] >= 0
                           for c in data.contact[:data.ncon])
            mujoco.mj_getState(served.model, data, state, spec)
            np.testing.assert_array_equal(physics[0], state)
        assert np.isfinite(state).all()
    finally:
        env.close()
    assert touched > 0, "the trial never touched the furniture: it tests nothing about it"


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_pd_targets_in_place_are_the_batched_targets_to_the_bit(dtype):
    """control_step writes the PD targets in place (humanoid.action_to_target with
    `out`); training's held_targets builds them by the allocating path."""
    rng = np.random.default_rng(3)
    actions = (rng.normal(0.0, 0.8, (64, H.NUM_DOF)) * rng.choice([1.0, 3.0], (64, 1))).astype(dtype)
    actions[0, :4] = [np.nan, np.inf, -np.inf, -0.0]
    batched = H.action_to_target(actions)
    out = np.zeros(H.NUM_DOF)
    for a, want in zip(actions, batched):
        assert H.action_to_target(a, out=out) is out
        assert out.tobytes() == want.tobytes()
