"""A loaded foot stays where the contact solver puts it.

The PD damping of the character's drives is stiff; MuJoCo's implicit integrators
apply it after the constraint solve, with friction sized for the undamped inertia,
and a planted foot slid at 0.1-0.15 m/s under a fraction of its friction limit. The
model folds the damping into the joints' armature and steps with Euler
(`simulation.humanoid.joint_armature`): every velocity update is then the solver's.
"""
from __future__ import annotations

import json

import mujoco
import numpy as np

from simulation import humanoid as H
from services.schemas import Instruction, JobOptions, Scene
from worker.pipeline import run_job

from conftest import REPO


def test_the_model_folds_the_drive_damping_into_the_armature():
    model = H.build_model()
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
    assert not model.dof_damping.any()  # Euler would integrate it implicitly again
    for a, j in enumerate(H.JOINTS):
        dof = model.jnt_dofadr[model.actuator_trnid[a, 0]]
        assert model.dof_armature[dof] == float(f"{H.joint_armature(j):.6g}")  # as the MJCF writes it
        assert -model.actuator_biasprm[a, 2] == j.kd  # the drive keeps its damping


def test_every_velocity_update_is_the_contact_solvers():
    """Dropped onto the floor with its drives holding the rest pose, the character
    lands on its feet; on every physics step, contacts included, the new velocity
    is the old one plus a step of the solver's acceleration."""
    model = H.build_model()
    data = mujoco.MjData(model)
    data.qpos[:H.QPOS_SIZE] = H.standing_qpos()
    data.qpos[2] += 0.05
    H.action_to_target(np.zeros(H.NUM_DOF), out=data.ctrl)
    steps_with_feet_down = 0
    for _ in range(240):
        v0 = data.qvel.copy()
        mujoco.mj_step(model, data)
        np.testing.assert_allclose(data.qvel, v0 + model.opt.timestep * data.qacc, rtol=0, atol=1e-9)
        steps_with_feet_down += any(model.geom_bodyid[c.geom2] - 1 in H.FOOT_BODY_IDS
                                    for c in data.contact[:data.ncon])
    assert steps_with_feet_down > 100


def test_a_served_walk_plants_its_feet():
    """The corridor walk through the worker: the feet's median slide over their floor
    contacts is a person's (it was 0.10 m/s with the implicit integrator)."""
    ex = REPO / "examples" / "corridor_walk"
    scene = Scene.model_validate(json.loads((ex / "scene.json").read_text()))
    instruction = Instruction.model_validate(json.loads((ex / "instruction.json").read_text()))
    result = run_job(scene, instruction, JobOptions(seed=0, formats=["json"]))
    assert result.error is None, result.error
    motion = result.metrics["motion"]
    assert motion["contact_pairs"] > 300
    assert motion["slide_median_mps"] < 0.03, motion
    assert motion["penetration_max_m"] < 0.02, motion
