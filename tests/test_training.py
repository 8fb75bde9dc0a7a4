"""Training smoke tests: a few real iterations of AMP + PPO on each task, the ONNX
export checked against PyTorch, and resume from the checkpoint."""
import json
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from training.env import BatchedEnv  # noqa: E402
from training.motion_lib import MotionLibrary  # noqa: E402
from training.ppo_amp import AmpPpo, AmpPpoConfig  # noqa: E402
from training.tasks.follow import FollowTask  # noqa: E402
from training.tasks.sit import GetUpTask, SitTask  # noqa: E402
from training.train import export_policy  # noqa: E402

SMALL = dict(num_envs=12, horizon=4, minibatches=2, epochs=1, actor_hidden=(64, 32),
             critic_hidden=(64, 32), disc_hidden=(64, 32), disc_replay_size=1000)


def _trainer(task, tags, run_dir):
    lib = MotionLibrary.from_dir(tags=tags)
    env = BatchedEnv(task, lib, SMALL["num_envs"], nthread=1)
    demo = task.demo_amp(lib) if hasattr(task, "demo_amp") else lib.amp_transitions()
    return AmpPpo(AmpPpoConfig(**SMALL), env, demo, run_dir)


@pytest.mark.parametrize("name", ["follow", "sit", "getup"])
def test_a_few_iterations_export_and_resume(tmp_path, name, capsys):
    task = {"follow": lambda: FollowTask(imitation_weight=0.5),
            "sit": lambda: SitTask(objects_per_kind=1),
            "getup": lambda: GetUpTask(objects_per_kind=1)}[name]()
    trainer = _trainer(task, ("locomotion", "idle"), tmp_path / "run")
    trainer.train(iterations=2)
    log = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in log] == [1, 2]
    # Overlapped (the default), iteration 1 only collects; its batch is learned in 2.
    assert "policy_loss" not in log[0]
    assert np.isfinite(log[1]["policy_loss"]) and np.isfinite(log[1]["disc_loss"])
    assert (tmp_path / "run" / "checkpoint.pt").exists()

    entry = export_policy(trainer, name, tmp_path / "models")
    assert entry["onnx_max_abs_diff"] < 1e-4
    assert entry["obs_dim"] == trainer.env.obs_dim
    manifest = json.loads((tmp_path / "models" / "manifest.json").read_text())
    assert manifest["policies"][name]["sha256"] == entry["sha256"]

    from training.export import ship_checkpoint

    shipped = ship_checkpoint(name, tmp_path / "run" / "checkpoint.pt", tmp_path / "shipped")
    assert shipped["env_steps"] == trainer.env_steps and shipped["iteration"] == 2
    assert shipped["obs_dim"] == entry["obs_dim"] and shipped["onnx_max_abs_diff"] < 1e-4
    if name == "sit":  # `interscene eval --checkpoint`: the run's state, exported for the eval only
        from interscene.cli import main

        assert main(["eval", "sit", "--checkpoint", str(tmp_path / "run" / "checkpoint.pt"),
                     "--trials", "2", "--json"]) == 0
        last = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
        assert last["task"] == "sit" and last["trials"] == 2

    again = _trainer(task, ("locomotion", "idle"), tmp_path / "run")
    again.load()
    assert again.iteration == 2 and again.env_steps == trainer.env_steps
    for a, b in zip(again.actor.state_dict().values(), trainer.actor.state_dict().values()):
        assert torch.equal(a, b)
    trainer.env.close()
    again.env.close()


def test_seated_pose_database_round_trip_and_getup_starts(tmp_path):
    from training.state_db import load_seated_database as load_database
    from training.state_db import save_seated_database as save_database

    task = GetUpTask(objects_per_kind=1)
    task.build_models(3)
    db = {o: (q[:5], v[:5]) for o, (q, v) in enumerate(task._init_states)}
    save_database(db, tmp_path / "seated.npz")
    back = load_database(tmp_path / "seated.npz")
    assert sorted(back) == sorted(db)
    np.testing.assert_allclose(back[0][0], db[0][0], atol=1e-6)
    # A moved copy of the states, so a start from the database is told by its qpos.
    moved = {o: (q + np.r_[0.0, 0.0, 0.001, np.zeros(q.shape[1] - 3)], v) for o, (q, v) in db.items()}
    save_database(moved, tmp_path / "seated.npz")
    rng = np.random.default_rng(0)

    def share_from_db(share):
        task = GetUpTask(objects_per_kind=1, seated_db=str(tmp_path / "seated.npz"), seated_db_share=share)
        task.build_models(3)
        qpos, _, info = task.reset(rng, np.arange(3).repeat(20), None)
        hits = [np.isclose(q, moved[o][0], atol=1e-6).all(axis=1).any() for q, o in zip(qpos, info["obj_index"])]
        assert all(h == (r < 0) for h, r in zip(hits, info["ref_start"]) if h)  # no clip to track from the db
        return np.mean(hits)

    assert share_from_db(1.0) == 1.0
    assert share_from_db(0.0) == 0.0
    assert 0.25 < share_from_db(0.5) < 0.75


def test_sit_actor_starts_from_a_follow_checkpoint(tmp_path):
    """Transfer keeps the character-state pathway: the new actor equals the old one on
    any character state, whatever its own (differently sized) goal inputs say."""
    from simulation.observations import CHARACTER_STATE_DIM

    follow = _trainer(FollowTask(), ("locomotion", "idle"), tmp_path / "follow")
    with torch.no_grad():  # a non-trivial source: random weights and statistics
        for p in follow.actor.parameters():
            p.normal_(0, 0.1)
        follow.actor.norm.mean.normal_()
    follow.save()
    sit = _trainer(SitTask(objects_per_kind=1), ("locomotion", "idle"), tmp_path / "sit")
    sit.init_actor_from(tmp_path / "follow" / "checkpoint.pt", CHARACTER_STATE_DIM)
    state = torch.randn(16, CHARACTER_STATE_DIM)
    follow_goal = follow.actor.norm.mean[CHARACTER_STATE_DIM:].float().expand(16, -1)  # normalised to 0
    sit_goal = torch.randn(16, sit.env.obs_dim - CHARACTER_STATE_DIM)
    with torch.no_grad():
        expect = follow.actor(torch.cat([state, follow_goal], 1))
        got = sit.actor(torch.cat([state, sit_goal], 1))
    torch.testing.assert_close(got, expect, atol=1e-5, rtol=1e-5)
    assert torch.equal(sit.actor.log_std, follow.actor.log_std)
    follow.env.close()
    sit.env.close()


def test_render_policy_writes_a_contact_sheet(tmp_path):
    from training.analysis.render_policy import render_policy
    from worker.stub_policy import write_hold_policy

    models = write_hold_policy(tmp_path / "models")
    out = render_policy("follow", tmp_path / "frames.png", trials=1, seconds=0.3, columns=2,
                        model=str(models / "follow.onnx"))
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000
    # with a reference clip's row on top: one more row of the same width
    from PIL import Image

    with_reference = render_policy("follow", tmp_path / "beside.png", trials=1, seconds=0.3, columns=2,
                                   model=str(models / "follow.onnx"), window=(0.0, 0.3), reference="walk")
    one, two = Image.open(out), Image.open(with_reference)
    assert two.width == one.width and two.height == 2 * one.height
    # sit trials picked by object kind and start side (as the eval's breakdown names them)
    out = render_policy("sit", tmp_path / "behind_sofa.png", trials=1, seconds=0.1, columns=2,
                        kind="sofa", start="behind")  # the shipped sit policy
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_teacher_path_goes_around_the_seat_and_stops_in_front():
    from training.distill import APPROACH_SPEED, STOP_IN_FRONT, approach_points

    seat, facing, half = np.zeros((3, 2)), np.tile([1.0, 0.0], (3, 1)), np.full(3, 0.3)
    roots = np.array([[3.0, 0.0],    # in front: straight to the stop point
                      [-3.0, 1.0],   # behind, on the +y side: out to the +y corner first
                      [0.5, 0.0]])   # already at the stop point
    pts = approach_points(roots, seat, facing, half)
    assert pts.shape == (3, 10, 2)
    np.testing.assert_allclose(pts[0, :, 1], 0.0, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(pts[0, 0] - roots[0]), APPROACH_SPEED * 0.1, atol=1e-9)
    corner = np.array([0.9, 0.3 + 0.5])  # out in front, beside the footprint on the +y side
    heading = (pts[1, -1] - roots[1]) / np.linalg.norm(pts[1, -1] - roots[1])
    np.testing.assert_allclose(heading, (corner - roots[1]) / np.linalg.norm(corner - roots[1]), atol=1e-9)
    assert (pts[1, :, 1] > 0.3).all()  # never over the object
    np.testing.assert_allclose(pts[2], np.tile([STOP_IN_FRONT, 0.0], (10, 1)), atol=0.06)


def test_distill_warm_start_fits_the_teacher(tmp_path):
    from training.distill import distill_warm_start
    from simulation.observations import CHARACTER_STATE_DIM

    follow = _trainer(FollowTask(), ("locomotion", "idle"), tmp_path / "follow")
    follow.save()
    sit = _trainer(SitTask(objects_per_kind=1), ("locomotion", "idle"), tmp_path / "sit")
    sit.init_actor_from(tmp_path / "follow" / "checkpoint.pt", CHARACTER_STATE_DIM)
    loss = distill_warm_start(sit, tmp_path / "follow" / "checkpoint.pt", steps=5, fit_steps=50)
    assert np.isfinite(loss) and loss < 0.05
    assert sit.env.task.clip_init_prob == SitTask().clip_init_prob  # restored
    sit.train(iterations=1)  # and training goes on from the refreshed env state
    follow.env.close()
    sit.env.close()


def test_distill_with_clips_mixes_in_the_clip_frames(tmp_path):
    from training.bc import bc_dataset
    from training.distill import distill_warm_start
    from simulation.observations import CHARACTER_STATE_DIM

    follow = _trainer(FollowTask(), ("locomotion", "idle"), tmp_path / "follow")
    follow.save()
    sit = _trainer(SitTask(objects_per_kind=1), ("locomotion", "idle"), tmp_path / "sit")
    sit.init_actor_from(tmp_path / "follow" / "checkpoint.pt", CHARACTER_STATE_DIM)
    task = sit.env.task
    obs, act = bc_dataset(task.bc_motions(sit.env.motion_lib), task.demo_goals)
    import torch

    before = float(((sit.actor(torch.as_tensor(obs, dtype=torch.float32)) - torch.as_tensor(act)) ** 2).mean())
    distill_warm_start(sit, tmp_path / "follow" / "checkpoint.pt", steps=5, fit_steps=300, extra=(obs, act))
    after = float(((sit.actor(torch.as_tensor(obs, dtype=torch.float32)) - torch.as_tensor(act)) ** 2).mean())
    assert after < 0.5 * before, (before, after)  # the clips' frames were fitted too
    follow.env.close()
    sit.env.close()


def test_aligned_seated_frames_sit_near_the_target_on_every_training_object():
    """Each training object's mid-seated clip frame, aligned to it, puts the pelvis
    within 8 cm of the sit target (5 cm above the seat-top centre): on high seats
    and deep sofas too."""
    from training.tasks.sit import align_to_seat, clips_for_seat, seated_frames

    task = SitTask()
    worst = 0.0
    for obj in task.objects:
        m = clips_for_seat(task.clips, obj.furniture.seat)[0]
        q, _v = align_to_seat(m, obj.furniture.seat)
        seated = np.flatnonzero(seated_frames(m))
        worst = max(worst, float(np.linalg.norm(q[seated[len(seated) // 2], :3] - obj.target)))
    assert worst < 0.08, worst


@pytest.mark.parametrize("cls", [SitTask, GetUpTask])
def test_clip_starts_track_the_rest_of_their_clip(cls):
    task = cls(objects_per_kind=1, clip_init_prob=1.0, imitation_weight=1.0)
    task.build_models(3)
    rng = np.random.default_rng(0)
    qpos, qvel, part = task.reset(rng, np.arange(3), MotionLibrary.from_dir(tags=("idle",)))
    starts = part["ref_start"]
    steps = np.zeros(3, dtype=np.int64)
    ref = task.reference_joints(starts, steps)
    for i in np.flatnonzero(starts >= 0):  # at the start the reference is the start pose itself
        np.testing.assert_allclose(ref[i], qpos[i, 7:], atol=1e-5)
    later = task.reference_joints(starts, steps + 10_000)  # held at the clip's last frame
    assert np.isfinite(later[starts >= 0]).all() and np.isnan(later[starts < 0]).all()
    from simulation.observations import body_states

    bs = body_states(qpos, qvel)
    with_pose, *_ = task.evaluate(dict(part), bs, steps + 1, qpos)
    task.imitation_weight = 0.0
    without, *_ = task.evaluate(dict(part, near_steps=np.zeros(3, dtype=np.int64)), bs, steps + 1, qpos)
    assert (with_pose >= without).all() and (with_pose[starts >= 0] > without[starts >= 0]).all()
    if cls is SitTask:
        assert (starts >= 0).all()


def test_gait_figures_of_the_reference_walk():
    from training.analysis.gait import gait_stats

    walk = next(m for m in MotionLibrary.from_dir(tags=("locomotion",)).motions if m.name == "walk_start_stop")
    g = gait_stats(walk.qpos[:, None], np.array([walk.num_frames]))
    assert 1.0 < g["cadence_steps_per_s"] < 2.5 and 0.3 < g["step_length_m"] < 0.9, g
    assert g["swing_clearance_m"] > 0.05 and g["stance_slide_mps"] < 0.1 and g["flight_share"] < 0.1, g
    from simulation import humanoid as H

    still = np.repeat(H.standing_qpos()[None, None], 90, axis=0)
    s = gait_stats(still, np.array([90]))
    assert s["speed_mps"] is None and s["flight_share"] is None  # never moving: nothing counted


@pytest.mark.parametrize("name", ["sit", "getup"])
def test_interaction_eval_reports_the_issue_fields(name):
    from training.evaluate import eval_interaction, eval_follow
    from worker.stub_policy import hold_action

    def hold(obs):  # holds the standing pose: never sits, never stands up from a seat
        return np.tile(hold_action(), (len(obs), 1)).astype(np.float64)

    r = eval_interaction(hold, name, trials=4, seed=0, seconds=1.0)
    assert set(r) == {"task", "trials", "success_rate", "exec_time_s", "error_mm", "fall_rate",
                      "max_penetration_m", "motion", "motion_reference", "breakdown"}
    # 1 s of trials: at most 31 frames each (fewer after a fall); the clips have many more
    assert 4 < r["motion"]["frames"] <= 4 * 31 and r["motion_reference"]["frames"] > 1000
    assert r["motion_reference"]["skating_ratio"] < 0.05
    assert r["task"] == name and r["trials"] == 4 and 0.0 <= r["success_rate"] <= 1.0
    assert r["max_penetration_m"] >= 0.0
    parts = r["breakdown"]
    assert sum(v["trials"] for v in parts["by_kind"].values()) == 4
    assert set(parts["by_kind"]) <= {"chair", "stool", "sofa"}
    # where the character started, seen from the seat: standing sit starts only
    assert (sum(v["trials"] for v in parts["by_start"].values()) == 4) if name == "sit" else "by_start" not in parts
    if name == "sit":  # 1-5 m away, standing still: no success
        assert r["success_rate"] == 0.0 and r["exec_time_s"] is None
        f = eval_follow(hold, trials=4, seed=0, seconds=1.0)
        assert set(f) == {"task", "trials", "success_rate", "mean_error_m", "fall_rate", "motion",
                          "motion_reference"}
        assert 4 < f["motion"]["frames"] <= 4 * 31 and f["motion_reference"]["walk_speed_mps"] > 0.5
        # From get-up hand-overs on the test objects: the first 0.5 s are the stand,
        # so holding still is on the path.
        from training.handover_states import TEST_OUT

        f = eval_follow(hold, trials=4, seed=0, seconds=0.4, handover_db=str(TEST_OUT))
        assert f["success_rate"] == 1.0 and f["mean_error_m"] < 0.05


def test_front_start_sit_trials_stand_just_in_front_of_the_seat():
    """`interscene eval sit --front`: held-out trials start where the service's walk
    hands over, 0.25-0.7 m ahead of the seat's front edge (not 1-5 m away)."""
    from training.evaluate import _start_trials, interaction_task

    task = interaction_task("sit", 1.0, front_start=True)
    env, state, _obs, _rng, _steps = _start_trials(task, 16, 0, 1.0)
    env.close()
    for i, k in enumerate(state.task["obj_index"]):
        seat = task.objects[k].furniture.seat
        ahead = float(np.dot(state.qpos[i, :2] - np.asarray(seat.front_center), seat.facing))
        assert task.front_start_m[0] - 0.01 < ahead < task.front_start_m[1] + 0.01
    assert interaction_task("sit", 1.0).front_start_share == 0.0


def test_overlapped_collection_learns_every_batch_and_reproduces_its_run(tmp_path):
    """With overlap_collection the learner updates on one batch while the next is
    collected; every collected batch is learned by the end, and the run is the same
    run again from the same seed (the two threads draw from separate generators)."""
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))

    def run(name, **cfg):
        env = BatchedEnv(FollowTask(), lib, SMALL["num_envs"], nthread=1)
        trainer = AmpPpo(AmpPpoConfig(**{**SMALL, **cfg}), env, lib.amp_transitions(), tmp_path / name)
        updates = []
        learn = trainer.update
        trainer.update = lambda batch: updates.append(trainer.env_steps) or learn(batch)
        trainer.train(iterations=3)
        env.close()
        log = [json.loads(line) for line in (tmp_path / name / "log.jsonl").read_text().splitlines()]
        return trainer, updates, log

    a, updates, log = run("a", overlap_collection=True, disc_minibatch=8, bc_minibatch=8)
    assert len(updates) == 3 and a.env_steps == 3 * SMALL["num_envs"] * SMALL["horizon"]
    assert "disc_loss" not in log[0] and all(np.isfinite(r["disc_loss"]) for r in log[1:])
    # Acted by the policy one update behind: the weight is the start policy's
    # probability over the acting one's, no longer exactly 1.
    assert log[2]["is_weight"] != 1.0
    b, _, _ = run("b", overlap_collection=True, disc_minibatch=8, bc_minibatch=8)
    for x, y in zip(a.actor.state_dict().values(), b.actor.state_dict().values()):
        assert torch.equal(x, y)
    _, updates, log = run("sequential", overlap_collection=False)
    assert len(updates) == 3 and all(abs(r["is_weight"] - 1.0) < 1e-5 for r in log)


def test_discriminator_gradient_penalty_on_a_subset_of_the_reference_samples(tmp_path):
    """disc_gp_samples: the gradient penalty is the mean squared input gradient over
    the first k reference samples, while the least-squares loss still scores all of
    them."""
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    env = BatchedEnv(FollowTask(), lib, SMALL["num_envs"], nthread=1)
    cfg = AmpPpoConfig(**SMALL, disc_gp_samples=5, disc_bf16=False)
    trainer = AmpPpo(cfg, env, lib.amp_transitions(), tmp_path / "run")
    m, k = 16, 5
    torch.manual_seed(3)
    demo = trainer.demo[torch.randint(0, trainer.demo.shape[0], (m,))].clone().requires_grad_(True)
    scores = trainer.disc(demo)
    grads = torch.autograd.grad(scores.sum(), demo)[0]  # one row's score depends on its row only
    per_sample = grads.pow(2).sum(-1)
    policy = torch.randn(m, env.amp_dim)
    torch.manual_seed(3)
    step = trainer._disc_step(policy)
    assert step["grad_penalty"] == pytest.approx(float(per_sample[:k].mean()), rel=1e-4)
    assert step["grad_penalty"] != pytest.approx(float(per_sample.mean()), rel=1e-2)
    assert step["disc_demo"] == pytest.approx(float(scores.mean()), rel=1e-4, abs=1e-6)
    env.close()


def test_discriminator_instance_noise_keeps_the_scores_graded(tmp_path):
    """disc_input_noise: with noise on both sides of every discriminator step, the
    same steps on the same two sets (policy = reference moved by half a std in
    every feature) leave the scores of the clean sets closer together; the style
    reward of the policy set is then higher."""
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    env = BatchedEnv(FollowTask(), lib, SMALL["num_envs"], nthread=1)
    margins, rewards = {}, {}
    for noise in (0.0, 1.0):
        torch.manual_seed(0)
        cfg = AmpPpoConfig(**SMALL, disc_bf16=False, disc_lr=1e-3, disc_input_noise=noise)
        trainer = AmpPpo(cfg, env, lib.amp_transitions(), tmp_path / f"run{noise}")
        policy = trainer.demo[:256] + 0.5 * trainer.disc.std
        for _ in range(150):
            trainer._disc_step(policy[torch.randint(0, 256, (64,))])
        with torch.no_grad():
            margins[noise] = float(trainer.disc(trainer.demo).mean() - trainer.disc(policy).mean())
            rewards[noise] = float(trainer.disc.style_reward(policy).mean())
    assert margins[0.0] > 0.3  # the clean step separates the sets
    assert margins[1.0] < 0.5 * margins[0.0]
    assert rewards[1.0] > rewards[0.0]
    env.close()


def test_step_observations_after_resets_are_the_observation_of_the_state():
    """BatchedEnv.step reuses the reset's body states for restarted rows and the
    task's stacked object table: its observations (and the body states it returns
    with them) equal observe() of the state, and the table equals each object's own
    goal frame."""
    from simulation import observations as O

    task = SitTask(objects_per_kind=2)
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    env = BatchedEnv(task, lib, 16, nthread=1)
    rng = np.random.default_rng(0)
    state = env.initial_state(rng)
    action = np.random.default_rng(1).uniform(-1, 1, (16, 28))  # falls soon: resets
    restarted = 0
    for _ in range(40):
        state, out = env.step(rng, state, action)
        restarted += int((out.terminated | out.truncated).sum())
        np.testing.assert_allclose(out.obs, env.observe(state), atol=1e-12)
        fresh = O.body_states(state.qpos, state.qvel)  # out.body_states: what out.obs observes
        for got, want in zip((out.body_states.pos, out.body_states.linvel), (fresh.pos, fresh.linvel)):
            np.testing.assert_allclose(got, want, atol=1e-12)
    assert restarted > 0
    index = np.array([3, 0, 3, len(task.objects) - 1])
    pos, yaw, corners, target = task.object_arrays(index)
    for row, k in enumerate(index):
        frame = task.objects[k].goal_frame
        np.testing.assert_array_equal(pos[row], frame[0])
        assert yaw[row] == frame[1]
        np.testing.assert_array_equal(corners[row], frame[2])
        np.testing.assert_array_equal(target[row], task.objects[k].target)
    env.close()


def test_a_resumed_run_keeps_its_hyperparameters(tmp_path):
    from training.train import run_config

    assert run_config(None) == AmpPpoConfig()
    task = FollowTask()
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    env = BatchedEnv(task, lib, SMALL["num_envs"], nthread=1)
    trainer = AmpPpo(AmpPpoConfig(**SMALL, std_bounds=(0.005, 0.015)), env, lib.amp_transitions(), tmp_path / "run")
    trainer.save()
    env.close()
    cfg = run_config(tmp_path / "run" / "checkpoint.pt")
    assert cfg.std_bounds == (0.005, 0.015) and cfg.actor_hidden == SMALL["actor_hidden"]
    assert run_config(tmp_path / "run" / "checkpoint.pt",
                      overrides={"std_bounds": (0.005, 0.01)}).std_bounds == (0.005, 0.01)


@pytest.mark.parametrize("cls", [SitTask, GetUpTask])
def test_discriminator_demos_show_every_training_object(cls):
    """The discriminator's reference transitions are conditioned on the same objects
    as the rollouts (each training object, the clips aligned to it), not only on the
    clips' own few seats, and no pair spans the raise of the seated frames."""
    from simulation.observations import AMP_FRAME_DIM, OBJECT_FEATURE_DIM

    task = cls(objects_per_kind=2)
    demo = task.demo_amp(None)
    corners = demo[:, -OBJECT_FEATURE_DIM + 11:].reshape(-1, 8, 3)
    # the bounding box's size does not depend on where the character stands
    size = np.round(np.linalg.norm(corners[:, :, None] - corners[:, None], axis=-1).max(axis=(1, 2)), 4)
    objects = {round(float(np.linalg.norm(o.bbox_corners[:, None] - o.bbox_corners[None], axis=-1).max()), 4)
               for o in task.objects}
    assert set(size.tolist()) == objects and len(objects) == len(task.objects)
    clip_step = max(np.abs(np.diff(m.qpos[:, 2])).max() for m in task.clips)
    root_height_step = np.abs(demo[:, AMP_FRAME_DIM] - demo[:, 0])
    assert root_height_step.max() <= clip_step + 1e-6, (root_height_step.max(), clip_step)


def test_lowering_share_starts_in_the_turn_and_lowering():
    """`lowering_share=1`: every clip start lies in the last seconds before a sit-down
    clip's pelvis rests on the seat (or just after)."""
    from training.motion_lib import MotionLibrary

    task = SitTask(objects_per_kind=1, clip_init_prob=1.0, lowering_share=1.0)
    task.build_models(6)
    _q, _v, info = task.reset(np.random.default_rng(0), np.arange(6).repeat(20),
                              MotionLibrary.from_dir(tags=("idle",)))
    ref = info["ref_start"]
    assert (ref >= 0).all() and task._ref_lowering[ref].all()
    clip = np.searchsorted(task._ref_offset, ref, side="right") - 1
    for r, c in zip(ref, clip):
        m = task._ref_clips[c]
        before = (m.meta["phases"]["seated_from"] - (r - task._ref_offset[c])) / m.fps
        assert -0.5 < before <= task.lowering_s + 1e-9


def test_hold_seated_starts_run_past_the_iet():
    """With `hold_seated_starts`, an episode that starts seated is not cut by IET
    (it teaches holding the seat); one that starts on the approach still is."""
    from simulation import observations as O

    task = SitTask(objects_per_kind=1, clip_init_prob=1.0, hold_seated_starts=True, iet_steps=2)
    task.build_models(3)
    from training.motion_lib import MotionLibrary

    qpos, qvel, info = task.reset(np.random.default_rng(1), np.arange(3).repeat(30),
                                  MotionLibrary.from_dir(tags=("idle",)))
    seated = task._ref_seated[info["ref_start"]]
    assert seated.any() and (~seated).any()
    assert (info["iet_exempt"] == seated).all()
    bs = O.body_states(qpos, qvel)
    info["near_steps"][:] = 5  # past the IET threshold for all
    _, success, _, trunc = task.evaluate(info, bs, np.zeros(len(qpos), dtype=int))
    assert not trunc[seated].any() and trunc[~seated].all()


def test_sit_discriminator_demos_include_walks_under_standing_start_placements():
    """The sit demos add the library's walks (a `walk_demo_share` of the set), each
    conditioned on a training object 1-5 m away, as the standing starts place it."""
    from simulation.observations import AMP_FRAME_DIM, OBJECT_FEATURE_DIM
    from training.motion_lib import MotionLibrary

    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    task = SitTask(objects_per_kind=2)
    seats_only = task.demo_amp(None)
    demo = task.demo_amp(lib)
    walks = demo[len(seats_only):]
    assert abs(len(walks) / len(demo) - task.walk_demo_share) < 0.02
    object_xy = walks[:, 2 * AMP_FRAME_DIM:2 * AMP_FRAME_DIM + 2]
    d = np.linalg.norm(object_xy, axis=1)
    assert d.min() > task.start_distance[0] - 0.05 and d.max() < task.start_distance[1] + 0.05
    assert not GetUpTask(objects_per_kind=1).walk_demos


def test_root_tracking_rewards_the_aligned_clip_root():
    """With `root_tracking`, a clip start's imitation reward is highest on the clip's
    own aligned root and falls when the root is turned away or moved."""
    from simulation import observations as O
    from training.motion_lib import MotionLibrary

    task = SitTask(objects_per_kind=1, clip_init_prob=1.0, root_tracking=True, imitation_weight=1.0)
    task.build_models(3)
    qpos, qvel, info = task.reset(np.random.default_rng(2), np.arange(3).repeat(8),
                                  MotionLibrary.from_dir(tags=("idle",)))
    steps = np.zeros(len(qpos), dtype=int)
    ref = task.reference_roots(info["obj_index"], info["ref_start"], steps)
    assert np.allclose(ref[:, :3], qpos[:, :3], atol=1e-5)
    bs = O.body_states(qpos, qvel)
    on_clip, *_ = task.evaluate(dict(info), bs, steps, qpos)
    moved = qpos.copy()
    moved[:, 0] += 0.5
    off, *_ = task.evaluate(dict(info, near_steps=np.zeros(len(qpos), dtype=np.int64)), bs, steps, moved)
    assert (on_clip - off > 0.1).all()


def test_front_starts_stand_just_in_front_of_the_seat():
    """`front_start_share=1`: standing starts within `front_start_m` ahead of the
    seat's front edge (and 15 cm to either side)."""
    from training.motion_lib import MotionLibrary

    task = SitTask(objects_per_kind=1, clip_init_prob=0.0, front_start_share=1.0)
    task.build_models(3)
    qpos, _v, info = task.reset(np.random.default_rng(3), np.arange(3).repeat(10),
                                MotionLibrary.from_dir(tags=("idle",)))
    for q, k in zip(qpos, info["obj_index"]):
        seat = task.objects[k].furniture.seat
        rel = q[:2] - np.asarray(seat.front_center)
        ahead = rel @ np.asarray(seat.facing)
        side = rel @ np.array([-seat.facing[1], seat.facing[0]])
        assert task.front_start_m[0] - 1e-9 <= ahead <= task.front_start_m[1] + 1e-9 and abs(side) <= 0.15


def test_behind_starts_stand_behind_the_seat_at_the_usual_distance():
    """`behind_start_share=1`: every 1-5 m standing start lies within 60 degrees of
    the seat's back direction; the default keeps a uniform bearing (some in front)."""
    from training.motion_lib import MotionLibrary

    lib = MotionLibrary.from_dir(tags=("idle",))
    bearings = {}
    for share in (1.0, 0.0):
        task = SitTask(objects_per_kind=1, clip_init_prob=0.0, behind_start_share=share)
        task.build_models(3)
        qpos, _v, info = task.reset(np.random.default_rng(5), np.arange(3).repeat(20), lib)
        out = []
        for q, k in zip(qpos, info["obj_index"]):
            obj = task.objects[k]
            rel = q[:2] - obj.position[:2]
            assert task.start_distance[0] - 1e-9 <= np.linalg.norm(rel) <= task.start_distance[1] + 1e-9
            back = obj.yaw + np.radians(obj.furniture.seat.facing_yaw_deg) + np.pi
            out.append(np.degrees(np.angle(np.exp(1j * (np.arctan2(rel[1], rel[0]) - back)))))
        bearings[share] = np.abs(out)
    assert (bearings[1.0] <= 60.0 + 1e-6).all()
    assert (bearings[0.0] > 90.0).any()


def test_standing_starts_stand_clear_of_the_object():
    """A 1 m start beside a wide sofa would stand in it: such starts move out along
    their bearing until the root is STAND_CLEARANCE outside the footprint box; starts
    already clear stay exactly where the drawn distance puts them."""
    from training.tasks.sit import STAND_CLEARANCE, seat_frame_box

    task = SitTask(objects_per_kind=1, clip_init_prob=0.0, start_distance=(1.0, 1.0))
    task.build_models(3)
    lib = MotionLibrary.from_dir(tags=("idle",))
    qpos, _v, info = task.reset(np.random.default_rng(4), np.arange(3).repeat(40), lib)
    moved = 0
    for q, k in zip(qpos, info["obj_index"]):
        obj = task.objects[k]
        centre, facing, box = seat_frame_box(obj)
        rel = q[:2] - centre
        u, v = rel @ facing, rel @ np.array([-facing[1], facing[0]])
        outside = max(box[0] - u, u - box[1], box[2] - v, v - box[3])
        assert outside >= STAND_CLEARANCE - 1e-6
        d = np.linalg.norm(q[:2] - obj.position[:2])
        assert d >= 1.0 - 1e-6
        if d > 1.0 + 1e-6:
            moved += 1
            assert abs(outside - STAND_CLEARANCE) < 1e-6  # moved just far enough
    assert moved > 0  # a sofa's sides are more than 0.7 m from its centre


def test_around_starts_come_from_the_walk_round_the_object():
    """`around_share=1`: clip starts outside the lowering are frames of the around
    clips before their turn, and some of them stand behind the seat's front edge."""
    from training.motion_lib import MotionLibrary
    from training.tasks.sit import is_around_clip

    task = SitTask(objects_per_kind=1, clip_init_prob=1.0, around_share=1.0)
    task.build_models(3)
    qpos, _v, info = task.reset(np.random.default_rng(7), np.arange(3).repeat(20),
                                MotionLibrary.from_dir(tags=("idle",)))
    clip_of = np.repeat(np.arange(len(task._ref_clips)), [m.num_frames for m in task._ref_clips])
    behind = []
    for q, k, ref in zip(qpos, info["obj_index"], info["ref_start"]):
        assert ref >= 0 and is_around_clip(task._ref_clips[clip_of[ref]])
        assert not task._ref_lowering[ref] and not task._ref_seated[ref]
        seat = task.objects[k].furniture.seat
        behind.append((q[:2] - np.asarray(seat.front_center)) @ np.asarray(seat.facing) < 0.0)
    assert any(behind)


def test_approach_route_goes_round_the_back_of_a_sofa_and_straight_to_a_stool():
    """approach_route: in front of a seat, straight to its centre; behind a sofa, by
    a point beyond its back corner, then one in front of its front corner, and no leg
    of that way crosses the footprint; a stool is reached straight from anywhere."""
    from training.tasks.sit import approach_route, seat_frame_box

    task = SitTask(objects_per_kind=1, clip_init_prob=0.0)
    kinds = {o.furniture.kind: o for o in task.objects}
    centre, facing, box = seat_frame_box(kinds["sofa"])
    across = np.array([-facing[1], facing[0]])
    at = lambda u, v: centre + u * facing + v * across  # noqa: E731
    starts = np.array([at(3.0, 0.0), at(box[0] - 1.5, 0.2), at(0.0, box[3] + 1.0)])
    n = len(starts)
    tile = lambda a: np.tile(a, (n, 1))  # noqa: E731
    way, length = approach_route(starts, tile(centre), tile(facing), tile(box), np.ones(n, bool))
    assert np.allclose(way[0], centre) and np.isclose(length[0], 3.0)
    straight = np.linalg.norm(starts - centre, axis=1)
    assert (length[1:] > straight[1:] + 0.3).all()

    def crosses_box(a, b):
        t = np.linspace(0, 1, 200)[:, None]
        rel = a + t * (b - a) - centre
        u, v = rel @ facing, rel @ across
        return ((u > box[0]) & (u < box[1]) & (v > box[2]) & (v < box[3])).any()

    # from behind: follow the waypoints until the way runs straight to the seat
    here, legs = starts[1], 0
    while True:
        nxt, _ = approach_route(here[None], centre[None], facing[None], box[None], np.ones(1, bool))
        if np.allclose(nxt[0], centre):
            break
        assert not crosses_box(here, nxt[0])
        here, legs = nxt[0], legs + 1
    assert legs == 2
    # the first waypoint from beside is out in front of the front edge
    assert (way[2] - centre) @ facing > box[1]
    # a deep narrow seat (front corner outside the 45 degree wedge): the corner
    # waypoint still sees the seat centre through the front edge
    deep = np.array([-0.3, 0.4, -0.2, 0.2])
    nxt, _ = approach_route(np.array([[0.0, 1.0]]), np.zeros((1, 2)), np.array([[1.0, 0.0]]), deep[None],
                            np.ones(1, bool))
    again, _ = approach_route(nxt, np.zeros((1, 2)), np.array([[1.0, 0.0]]), deep[None], np.ones(1, bool))
    assert nxt[0, 0] > deep[1] and nxt[0, 1] >= deep[3] and np.allclose(again, 0.0)
    stool_way, stool_length = approach_route(starts, tile(centre), tile(facing), tile(box), np.zeros(n, bool))
    assert np.allclose(stool_way, centre) and np.allclose(stool_length, straight)


def test_route_reward_takes_the_near_bonus_away_from_a_sofa_back():
    """Standing still just behind a sofa's back is within sqrt(0.5) m of its seat: the
    paper's reward pays the near bonus there, the route reward does not; walking
    round the sofa pays more than walking into its back; in front of the seat and for
    a stool the two rewards are the same."""
    from simulation import observations as O
    from training.tasks.common import PELVIS
    from training.tasks.sit import seat_frame_box

    plain = SitTask(objects_per_kind=1, clip_init_prob=0.0)
    route = SitTask(objects_per_kind=1, clip_init_prob=0.0, route_reward=True)
    plain.build_models(3)
    route.build_models(3)
    qpos, qvel, _ = plain.reset(np.random.default_rng(0), np.arange(3), MotionLibrary.from_dir(tags=("idle",)))
    kinds = [o.furniture.kind for o in plain.objects]
    sofa, stool = kinds.index("sofa"), kinds.index("stool")
    centre, facing, box = seat_frame_box(plain.objects[sofa])
    across = np.array([-facing[1], facing[0]])
    cases = [  # (object, root xy, root velocity xy)
        (sofa, centre + (box[0] - 0.2) * facing, np.zeros(2)),  # still, at the back
        (sofa, centre + (box[0] - 1.0) * facing, 1.5 * facing),  # walking into the back
        (sofa, centre + (box[0] - 1.0) * facing + 0.2 * across, 1.5 * across),  # walking round
        (sofa, centre + 2.0 * facing, -1.5 * facing),  # in front, walking up
        (stool, centre - 0.5 * facing, np.zeros(2)),
    ]
    bs = O.body_states(np.repeat(qpos[:1], len(cases), 0), np.repeat(qvel[:1], len(cases), 0))
    for i, (_k, xy, vel) in enumerate(cases):
        bs.pos[i, :, :2] += xy - bs.pos[i, PELVIS, :2]
        bs.linvel[i, PELVIS, :2] = vel
    info = {"obj_index": np.array([k for k, _, _ in cases])}
    steps = np.zeros(len(cases), dtype=int)
    r_plain, *_ = plain.evaluate(dict(info, near_steps=np.zeros(len(cases), int)), bs, steps)
    r_route, *_ = route.evaluate(dict(info, near_steps=np.zeros(len(cases), int)), bs, steps)
    assert r_plain[0] > 0.3 and r_route[0] < 0.05
    assert r_route[2] > r_route[1] + 0.1 and r_plain[1] > r_plain[2]
    assert np.allclose(r_plain[3:], r_route[3:])


def _rewards_at_offsets(tasks, offsets):
    """Each sit task's reward with the standing character moved so that its root is
    at the seat target plus each of `offsets` (m, world frame), one env per offset."""
    from simulation import observations as O
    from training.tasks.common import PELVIS

    n = len(offsets)
    for task in tasks:
        task.build_models(n)
    qpos, qvel, _ = tasks[0].reset(np.random.default_rng(0), np.arange(n), MotionLibrary.from_dir(tags=("idle",)))
    target = tasks[0].object_arrays(np.zeros(1, int))[3][0]
    bs = O.body_states(np.repeat(qpos[:1], n, 0), np.repeat(qvel[:1], n, 0))
    bs.pos += (target + np.asarray(offsets) - bs.pos[:, PELVIS])[:, None, :]
    info = {"obj_index": np.zeros(n, int)}
    return [task.evaluate(dict(info, near_steps=np.zeros(n, int)), bs, np.zeros(n, int))[0] for task in tasks]


def test_precision_reward_pays_for_the_last_centimetres_near_the_seat_only():
    """With `precision_reward` a root 1 cm from the seat target horizontally earns
    clearly more than one 6 cm off (the paper's r_near hardly tells them apart);
    farther than the near distance the reward is the paper's."""
    plain = SitTask(objects_per_kind=1, clip_init_prob=0.0)
    precise = SitTask(objects_per_kind=1, clip_init_prob=0.0, precision_reward=0.3)
    r_plain, r_precise = _rewards_at_offsets([plain, precise], [(0.01, 0, 0), (0.06, 0, 0), (2.0, 0, 0)])
    assert r_plain[0] - r_plain[1] < 0.03
    assert (r_precise[0] - r_precise[1]) - (r_plain[0] - r_plain[1]) > 0.1
    assert np.isclose(r_precise[2], r_plain[2])
    # with precision_vertical a root 4 cm below the target earns less than at it
    vertical = SitTask(objects_per_kind=1, clip_init_prob=0.0, precision_reward=0.3, precision_vertical=True)
    r_h, r_v = _rewards_at_offsets([precise, vertical], [(0.01, 0, 0), (0, 0, -0.04), (2.0, 0, 0)])
    assert np.isclose(r_v[0], r_h[0]) and r_h[1] - r_v[1] > 0.05


def test_centring_reward_tells_one_centimetre_from_three_near_the_seat_only():
    """`centring_reward` pays clearly more 1 cm from the target horizontally than
    3 cm (where the 3D precision term hardly changes), and nothing past the near
    distance; the root 45 mm below the target, where it rests on a chair."""
    precise = SitTask(objects_per_kind=1, clip_init_prob=0.0, precision_reward=1.0, precision_vertical=True)
    centring = SitTask(objects_per_kind=1, clip_init_prob=0.0, precision_reward=1.0, precision_vertical=True,
                       centring_reward=1.0)
    r_p, r_c = _rewards_at_offsets([precise, centring], [(0, 0.01, -0.045), (0, 0.03, -0.045), (0, 2.0, -0.045)])
    assert r_p[0] - r_p[1] < 0.15
    assert (r_c[0] - r_c[1]) - (r_p[0] - r_p[1]) > 0.5
    assert np.isclose(r_c[2], r_p[2])


def test_clip_start_eval_bins_every_start():
    from training.analysis.clip_starts import BINS_S, clip_start_eval
    from worker.policy import open_policy
    from training.evaluate import _model_path

    rows = clip_start_eval(open_policy("sit", _model_path("sit", None)), starts=16, seconds=0.2)
    assert len(rows) == len(BINS_S) and sum(r["starts"] for r in rows) == 16
    assert all(r["reached"] is None or 0.0 <= r["reached"] <= 1.0 for r in rows)


def test_sit_bc_pairs_are_observed_as_the_policy_observes_them(tmp_path):
    """SitTask.bc_pairs: each pair's observation is what BatchedEnv.observe gives for
    that aligned clip state on that object; with `bc_weight` the trainer fits them."""
    from simulation import observations as O

    task = SitTask(objects_per_kind=1)
    obs, actions = task.bc_pairs()
    assert obs.shape[1] == O.CHARACTER_STATE_DIM + task.goal_dim and actions.shape == (len(obs), 28)
    assert np.abs(actions).max() <= 1.0
    # The first pair of object 0 is the first kept frame of its first aligned clip.
    from training.tasks.sit import align_to_seat, clips_for_seat, seated_frames

    obj = task.objects[0]
    m = clips_for_seat(task.clips, obj.furniture.seat)[0]
    qpos, qvel = align_to_seat(m, obj.furniture.seat)
    keep = (task._lowering_frames(m) | seated_frames(m))[:-1]
    f = int(np.flatnonzero(keep)[0])
    lib = MotionLibrary.from_dir(tags=("idle",))
    env = BatchedEnv(task, lib, 1, nthread=1)
    state = env.initial_state(np.random.default_rng(0))
    state.physics[:] = 0.0
    state.qpos[:] = qpos[f]
    state.qvel[:] = qvel[f]
    state.task["obj_index"][:] = 0
    assert np.allclose(env.observe(state)[0], obs[0], atol=1e-5)
    env.close()

    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    env = BatchedEnv(task, lib, SMALL["num_envs"], nthread=1)
    trainer = AmpPpo(AmpPpoConfig(**SMALL, bc_weight=1.0), env, task.demo_amp(lib), tmp_path / "run")
    trainer.train(iterations=2)
    log = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    assert log[-1]["bc_loss"] > 0.0
    env.close()
    with pytest.raises(ValueError, match="bc_pairs"):
        AmpPpo(AmpPpoConfig(**SMALL, bc_weight=1.0), BatchedEnv(FollowTask(), lib, 4, nthread=1),
               lib.amp_transitions(), tmp_path / "run2")


def test_getup_eval_starts_from_a_seated_database(tmp_path):
    """`interscene eval getup --seated-db`: the held-out trials start from the
    database's states on the test objects (here: a database of 2 states per object)."""
    from training.evaluate import eval_interaction, interaction_task
    from training.state_db import save_seated_database as save_database
    from worker.stub_policy import hold_action

    clip_task = interaction_task("getup", 1.0)
    clip_task.build_models(1)
    db = {o: (q[:2], v[:2]) for o, (q, v) in enumerate(clip_task._init_states)}
    save_database(db, tmp_path / "test_seated.npz")
    task = interaction_task("getup", 1.0, seated_db=str(tmp_path / "test_seated.npz"))
    task.build_models(1)
    # every test object starts from the database (the eval's share is 1)
    assert task.seated_db_share == 1.0 and len(task._db_states) == len(task.objects)
    assert all(len(q) == 2 for q, _ in task._db_states.values())

    def hold(obs):
        return np.tile(hold_action(), (len(obs), 1)).astype(np.float64)

    r = eval_interaction(hold, "getup", trials=4, seed=0, seconds=1.0, seated_db=str(tmp_path / "test_seated.npz"))
    assert r["trials"] == 4 and r["success_rate"] == 0.0  # the standing PD pose held: no rise in 1 s


def test_seated_checks_keep_a_seated_frame_and_reject_lying_back():
    """The database's checks pass an aligned seated clip frame on a stool and reject
    the same body tipped back 75 degrees about the pelvis (lying across the seat with
    the feet in the air), which touches the seat just as well."""
    import mujoco

    from simulation import humanoid as H
    from simulation.motion import quat_mul
    from training.seated_poses import seated_checks
    from training.tasks.sit import furniture_geoms_xml

    task = GetUpTask(objects_per_kind=2)
    task.build_models(1)
    k = next(i for i, o in enumerate(task.objects) if o.furniture.kind == "stool")
    model = mujoco.MjModel.from_xml_string(H.humanoid_mjcf(furniture_geoms_xml(task.objects[k].furniture)))
    data = mujoco.MjData(model)
    obj_geoms = {i for i in range(model.ngeom) if model.geom(i).name.startswith("obj:")}
    seat = task.objects[k].furniture.seat
    data.qpos[:] = task._init_states[k][0][0]
    data.ctrl[:] = data.qpos[7:]
    for _ in range(60):  # settle onto the seat (the aligned frame hovers a few mm)
        mujoco.mj_step(model, data)
    data.qvel[:] = 0.0
    mujoco.mj_forward(model, data)
    assert seated_checks(model, data, seat, obj_geoms)
    q = data.qpos.copy()
    # Tip back about the seat's lateral axis (the seat faces `facing`).
    fx, fy = seat.facing
    axis = np.array([fy, -fx, 0.0])  # turning about it takes the head backwards
    half = np.radians(75) / 2
    tilt = np.concatenate([[np.cos(half)], np.sin(half) * axis])
    q[3:7] = quat_mul(tilt[None], q[None, 3:7])[0]
    data.qpos[:] = q
    mujoco.mj_forward(model, data)
    head_minus_pelvis = data.xpos[H.BODY_NAMES.index("head") + 1][2] - data.xpos[1][2]
    assert head_minus_pelvis < 0.35
    assert not seated_checks(model, data, seat, obj_geoms)


def test_fill_database_tops_up_only_the_objects_short_of_the_quota():
    """`python -m training.seated_poses --fill`: objects already holding `per_object`
    states keep exactly those; the others get trials of the shipped sit policy of
    their own (front starts) and never more than the quota."""
    from worker.policy import open_policy
    from training.evaluate import _model_path
    from training.seated_poses import fill_database

    task = SitTask(split="test", objects_per_kind=1)
    task.build_models(1)
    full = (task._init_states[0][0][:3], task._init_states[0][1][:3])
    db = {0: full}
    out = fill_database(db, open_policy("sit", _model_path("sit", None)), per_object=3, num_objects=3, envs=16,
                        split="test", objects_per_kind=1, front_start_share=1.0, max_rounds=1, seconds=6.0)
    assert out[0][0] is full[0] and out[0][1] is full[1]
    assert all(len(q) <= 3 and len(q) == len(v) for q, v in out.values())
    assert set(out) - {0}, "no seated state on either short object in 16 front-start trials"


def test_clip_error_floor_is_the_aligned_clips_final_offset():
    """training.analysis.error_floor: per kind, the reference clips' own final root error on
    the seats. As drawn, the seated pelvis rests 4-10 cm above the seat top (thighs on
    the seat); held in physics it settles no higher, within 3 cm of the service's
    target height (F.SIT_TARGET_OFFSET, 5 cm), which is why the target is there."""
    from simulation import furniture as F
    from training.analysis.error_floor import clip_error_floor

    floor = clip_error_floor(objects_per_kind=1)
    assert set(floor) == {"chair", "stool", "sofa", "all"} and floor["all"]["objects"] == 3
    for row in floor.values():
        assert 0.0 < row["error_mm"] < 100.0
        assert 40.0 <= row["up_mm"] + 1000.0 * F.SIT_TARGET_OFFSET <= 100.0
        assert abs(row["up_mm"]) <= row["error_mm"] + 1e-6
    # held in physics by their PD targets the seated poses stay seated (within the
    # success radius) and settle no higher than drawn
    held = clip_error_floor(objects_per_kind=1, physical=True)
    for kind, row in held.items():
        assert 0.0 < row["error_mm"] < 200.0 and row["up_mm"] <= floor[kind]["up_mm"] + 5.0
        assert abs(row["up_mm"]) < 30.0


def test_handover_eval_runs_sit_get_up_and_walk_away_through_the_pipeline():
    """Each trial is one pipeline job on a test-split seat; the report says which
    step failed and agrees with the trials it lists."""
    from training.analysis.handover_eval import handover_eval, trial_job

    scene, instruction, kind = trial_job(1, 11)
    assert kind == "stool" and [a.do for a in instruction.actions] == ["sit", "walk_to"]
    out = handover_eval(3, 11)
    assert out["trials"] == 3 and 0.0 <= out["success_rate"] <= 1.0
    assert sum(out["failed_at"].values()) == len(out["failures"]) == round(3 * (1 - out["success_rate"]))
    assert set(out["failed_at"]) <= {"walk_to_seat", "sit", "getup", "stand", "walk_away", "other"}


def test_handover_eval_on_a_family_sits_on_a_chosen_seat_of_a_held_out_mesh_piece():
    """--family: the object is a test piece sent as a mesh, the sit names one of its
    seats, the start and the walk-away point lie outside its footprint, and the
    sit step's figures come from the service's metrics."""
    import base64
    import io

    import trimesh

    from simulation import upholstered as U
    from simulation.furniture import pose_points
    from training.analysis.handover_eval import family_trial_job, handover_eval

    for i in range(6):
        scene, instruction, where, height = family_trial_job(i, 11, "corner_sofa")
        obj = scene.objects[0]
        assert obj.kind == "mesh" and where in ("centre", "off_centre", "turned")
        piece = U.upholstered_split("test", 10, family="corner_sofa")[i].build()
        assert 0 <= instruction.actions[0].seat < len(piece.seats)
        assert height == piece.seats[instruction.actions[0].seat].height
        mesh = trimesh.load(io.BytesIO(base64.b64decode(obj.mesh.data)), file_type="obj", force="mesh")
        xy = pose_points(np.asarray(mesh.vertices), list(obj.pose.position), obj.pose.yaw_deg)[:, :2]
        for p in (np.array(scene.character.position), np.array(instruction.actions[1].position)):
            assert np.min(np.linalg.norm(xy - p, axis=1)) > 1.0
    out = handover_eval(2, 11, family="cushion_sofa")
    assert out["family"] == "cushion_sofa" and out["sit"]["reached"] <= 2
    assert out["sit"]["success_rate"] >= out["success_rate"]
    assert sum(out["failed_at"].values()) == len(out["failures"]) == round(2 * (1 - out["success_rate"]))


def test_iet_settle_speed_counts_only_the_settled_steps_within_the_radius():
    """With `iet_settle_speed` a root on the target that still moves faster than the
    threshold does not advance the IET count; a still one does, and ends the episode
    at `iet_steps`, as the plain count does for both."""
    from simulation import observations as O
    from training.tasks.common import PELVIS

    plain = SitTask(objects_per_kind=1, clip_init_prob=0.0, iet_steps=3)
    settled = SitTask(objects_per_kind=1, clip_init_prob=0.0, iet_steps=3, iet_settle_speed=0.1)
    for t in (plain, settled):
        t.build_models(2)
    qpos, qvel, _ = plain.reset(np.random.default_rng(0), np.arange(2), MotionLibrary.from_dir(tags=("idle",)))
    target = plain.object_arrays(np.zeros(1, int))[3][0]
    bs = O.body_states(np.repeat(qpos[:1], 2, 0), np.repeat(qvel[:1], 2, 0))
    bs.pos[:, :, :] += target - bs.pos[:, PELVIS:PELVIS + 1, :]
    bs.linvel[:, PELVIS] = 0.0
    bs.linvel[1, PELVIS, 2] = -0.3  # still coming down onto the seat
    info = {"obj_index": np.zeros(2, int)}
    for task, expect_steps in ((plain, [3, 3]), (settled, [3, 2])):
        state = dict(info, near_steps=np.full(2, 2))
        _, success, _, trunc = task.evaluate(state, bs, np.zeros(2, int))
        assert success.all()
        assert list(state["near_steps"]) == expect_steps
        assert list(trunc) == [s >= 3 for s in expect_steps]


def test_penetration_penalty_reads_the_object_contact_depth_from_sensors():
    """With `penetration_penalty` the training models carry one contact sensor per
    object geom; their reading matches the deepest character-object contact found
    by walking the contact list (as the eval measures it), and a root sunk 5 cm into
    the seat earns the full penalty less than the same pose without it."""
    import mujoco

    from simulation import humanoid as H
    from simulation import observations as O
    from training.tasks.sit import object_penetration

    task = SitTask(objects_per_kind=1, clip_init_prob=0.0, penetration_penalty=0.5)
    plain = SitTask(objects_per_kind=1, clip_init_prob=0.0)
    model = task.build_models(1)[0]
    plain.build_models(1)
    assert model.nsensordata == 2 * sum(1 for i in range(model.ngeom) if model.geom(i).name.startswith("obj:"))
    data = mujoco.MjData(model)
    seat_top = task.object_arrays(np.zeros(1, int))[3][0] - np.array([0.0, 0.0, task.target_offset])
    depths = []
    for sink in (0.0, 0.05):
        data.qpos[:] = H.standing_qpos()
        data.qpos[:3] = seat_top - np.array([0.0, 0.0, 0.45 + sink])  # standing in the seat, feet below it
        mujoco.mj_forward(model, data)
        obj = {i for i in range(model.ngeom) if model.geom(i).name.startswith("obj:")}
        walked = max([-c.dist for c in data.contact[:data.ncon] if c.geom1 in obj or c.geom2 in obj], default=0.0)
        read = object_penetration(data.sensordata.reshape(1, 1, -1))[0]
        assert np.isclose(read, max(walked, 0.0), atol=1e-9)
        depths.append(read)
    assert depths[1] > 0.03
    bs = O.body_states(data.qpos[None].copy(), data.qvel[None].copy())
    info = {"obj_index": np.zeros(1, int)}
    sens = np.repeat(data.sensordata.reshape(1, 1, -1), H.SUBSTEPS, axis=1)
    r_pen, *_ = task.evaluate(dict(info, near_steps=np.zeros(1, int)), bs, np.zeros(1, int), sensordata=sens)
    r_plain, *_ = plain.evaluate(dict(info, near_steps=np.zeros(1, int)), bs, np.zeros(1, int))
    assert np.isclose(r_plain[0] - r_pen[0], 0.5)


def test_walk_away_paths_stand_then_leave_as_the_scheduler_plans():
    from simulation.observations import TRAJ_DT
    from training.tasks.follow import walk_away_paths
    from worker.scheduler import TURN_START_DEG, TURN_STEP_DEG

    rng = np.random.default_rng(3)
    n = 400
    start = rng.uniform(-2, 2, (n, 2))
    heading = rng.uniform(-np.pi, np.pi, n)
    paths = walk_away_paths(rng, start, heading, 11.5)
    assert paths.shape == (n, int(np.ceil(11.5 / TRAJ_DT)) + 1, 2)
    np.testing.assert_allclose(paths[:, :5], np.repeat(start[:, None], 5, 1))  # at least 0.5 s of standing
    steps = np.linalg.norm(np.diff(paths, axis=1), axis=2)
    assert steps.max() <= 1.5 * TRAJ_DT + 1e-9  # no faster than the walker's top speed
    moved = np.linalg.norm(paths - start[:, None], axis=2)
    assert 0.3 < (moved[:, 10] < 1e-9).mean() < 0.7 and (moved[:, 16] > 0).all()  # stands 0.5-1.5 s
    # Where it sets off (0.3 m out) against where it is going (1.5 m out).
    first = paths[np.arange(n), np.argmax(moved > 0.3, axis=1)] - start
    later = paths[np.arange(n), np.argmax(moved > 1.5, axis=1)] - start
    set_off = np.degrees(np.abs(np.angle(np.exp(1j * (np.arctan2(first[:, 1], first[:, 0]) - heading)))))
    going = np.degrees(np.abs(np.angle(np.exp(1j * (np.arctan2(later[:, 1], later[:, 0]) - heading)))))
    sharp = going > TURN_START_DEG + 10
    assert sharp.sum() > 100 and np.allclose(set_off[sharp], TURN_STEP_DEG, atol=1.0)  # the side step
    mild = going < TURN_START_DEG - 10
    assert mild.sum() > 100 and np.all(np.abs(set_off[mild] - going[mild]) < 10)  # straight there


def test_follow_starts_from_handover_states(tmp_path):
    lib = MotionLibrary.from_dir(tags=("idle",))
    q, v = lib.states(*lib.sample_frames(np.random.default_rng(0), 8))
    q[:, 7:] += 0.01  # told apart from any clip frame by their joints
    np.savez(tmp_path / "handover.npz", qpos=q, qvel=v, kind=np.array(["chair"] * 8))

    def starts(share, **kw):
        task = FollowTask(handover_db=str(tmp_path / "handover.npz"), handover_share=share, **kw)
        qpos, _, info = task.reset(np.random.default_rng(1), np.arange(60), lib)
        hits = np.array([np.isclose(row[7:], q[:, 7:], atol=1e-9).all(axis=1).any() for row in qpos])
        np.testing.assert_allclose(info["traj"][:, 0], qpos[:, 0:2], atol=1e-9)  # paths start at the root
        return hits, qpos, info

    hits, qpos, _ = starts(1.0)
    assert hits.all() and np.allclose(qpos[:, 0:2], 0.0)
    assert not starts(0.0)[0].any()
    hits, _, info = starts(0.5, imitation_weight=0.5)
    assert 0.25 < hits.mean() < 0.75
    assert np.isnan(info["ref_joints"][hits]).all()  # nothing to imitate from a hand-over state


def test_handover_states_are_standing_after_the_shipped_getup():
    from simulation.observations import body_states
    from worker.policy import open_policy
    from training.evaluate import _model_path
    from training.handover_states import DEFAULT_SEATED_DB, collect_handover_states
    from simulation.humanoid import fallen_standing

    got = collect_handover_states(open_policy("getup", _model_path("getup", None)), DEFAULT_SEATED_DB, trials=6, seed=0)
    assert 4 <= len(got["qpos"]) <= 6 and got["qvel"].shape == (len(got["qpos"]), 34)
    assert not fallen_standing(body_states(got["qpos"], got["qvel"])).any()


def test_foot_slip_term_counts_only_feet_on_the_floor():
    from simulation import humanoid as H
    from simulation.observations import body_states
    from training.tasks.common import SLIP_SCALE, foot_slip_term

    q = np.repeat(H.standing_qpos()[None], 4, axis=0)
    v = np.zeros((4, H.QVEL_SIZE))
    v[1, 0] = SLIP_SCALE  # the whole body sliding along x: both planted feet slide
    v[2, 2] = 0.5  # moving straight up: no horizontal speed
    q[3, 2] += 0.05  # lifted clear of the floor while sliding
    v[3, 0] = 1.0
    term = foot_slip_term(body_states(q, v))
    np.testing.assert_allclose(term, [0.0, 1.0 - np.exp(-1.0), 0.0, 0.0], atol=1e-9)
    task = FollowTask(slip_penalty=0.3)
    traj = np.zeros((4, 200, 2))
    traj[:, :, 0] = q[:, 0:1]
    traj[:, :, 1] = q[:, 1:2]
    with_penalty, *_ = task.evaluate({"traj": traj}, body_states(q, v), np.zeros(4, dtype=np.int64))
    without, *_ = FollowTask().evaluate({"traj": traj}, body_states(q, v), np.zeros(4, dtype=np.int64))
    np.testing.assert_allclose(without - with_penalty, 0.3 * term)


def test_foot_skate_term_is_the_skating_figure_per_foot():
    from simulation import humanoid as H
    from simulation.motion_quality import SKATE_SPEED
    from simulation.observations import body_states
    from training.motion_lib import MotionLibrary
    from training.tasks.common import foot_skate_term

    q = np.repeat(H.standing_qpos()[None], 4, axis=0)
    v = np.zeros((4, H.QVEL_SIZE))
    v[1, 0] = 0.5 * SKATE_SPEED  # creeping under the figure's threshold: free
    v[2, 0] = 2.0 * SKATE_SPEED  # both planted feet skate: (v - threshold) / threshold = 1
    q[3, 2] += 0.05  # clear of the floor while sliding
    v[3, 0] = 1.0
    np.testing.assert_allclose(foot_skate_term(body_states(q, v)), [0.0, 0.0, 1.0 - np.exp(-1.0), 0.0], atol=1e-9)
    # The walk reference clips pay little.
    lib = MotionLibrary.from_dir(tags=("locomotion",))
    walk = next(m for m in lib.motions if m.name == "walk")
    assert foot_skate_term(body_states(walk.qpos, walk.qvel())).mean() < 0.06
    task = FollowTask(skate_penalty=0.7)
    traj = np.zeros((4, 200, 2))
    traj[:, :, 0], traj[:, :, 1] = q[:, 0:1], q[:, 1:2]
    with_penalty, *_ = task.evaluate({"traj": traj}, body_states(q, v), np.zeros(4, dtype=np.int64))
    without, *_ = FollowTask().evaluate({"traj": traj}, body_states(q, v), np.zeros(4, dtype=np.int64))
    np.testing.assert_allclose(without - with_penalty, 0.7 * foot_skate_term(body_states(q, v)))


def test_sit_and_get_up_subtract_the_same_foot_slip_and_skate_terms():
    from simulation import humanoid as H
    from simulation.observations import body_states
    from training.tasks.common import foot_skate_term, foot_slip_term
    from training.tasks.sit import GetUpTask

    q = np.repeat(H.standing_qpos()[None], 3, axis=0)
    v = np.zeros((3, H.QVEL_SIZE))
    v[1, 0] = 0.1  # planted feet sliding
    v[2, 1] = 0.3
    bs = body_states(q, v)
    term = foot_slip_term(bs, 0.02, 0.1)
    assert term[0] == 0.0 and term[1] > 0.5 and term[2] > 0.9
    for cls in (SitTask, GetUpTask):
        def reward(penalty):
            task = cls(objects_per_kind=1, slip_penalty=penalty, slip_contact_m=0.02, slip_scale=0.1)
            state = {"obj_index": np.zeros(3, dtype=np.int64), "near_steps": np.zeros(3, dtype=np.int64),
                     "target": np.zeros((3, 3))}
            return task.evaluate(state, bs, np.zeros(3, dtype=np.int64))[0]
        np.testing.assert_allclose(reward(0.0) - reward(0.4), 0.4 * term, err_msg=cls.__name__)
        skate = cls(objects_per_kind=1, skate_penalty=0.5)
        state = {"obj_index": np.zeros(3, dtype=np.int64), "near_steps": np.zeros(3, dtype=np.int64),
                 "target": np.zeros((3, 3))}
        np.testing.assert_allclose(reward(0.0) - skate.evaluate(state, bs, np.zeros(3, dtype=np.int64))[0],
                                   0.5 * foot_skate_term(bs), err_msg=cls.__name__)


def test_sit_skate_penalty_can_spare_the_seated_feet():
    """skate_seated=False: no skate penalty within the success radius (the seated
    feet are seated_feet_penalty's), the same penalty outside it."""
    from simulation import humanoid as H
    from simulation.observations import body_states
    from training.tasks.common import foot_skate_term

    task = SitTask(objects_per_kind=1)
    target = task.object_arrays(np.zeros(1, dtype=np.int64))[3][0]
    q = np.repeat(H.standing_qpos()[None], 2, axis=0)
    # Row 0: the pelvis on the target (the feet then below the floor: in contact), row 1 standing.
    q[0, :2] = target[:2]
    q[0, 2] = target[2] + (q[0, 2] - body_states(q[:1], np.zeros((1, H.QVEL_SIZE))).pos[0, 0, 2])
    v = np.zeros((2, H.QVEL_SIZE))
    v[:, 0] = 0.4  # both skating
    bs = body_states(q, v)
    skate = foot_skate_term(bs)
    assert (skate > 0.5).all()

    def evaluate(**kw):
        t = SitTask(objects_per_kind=1, skate_penalty=0.5, **kw)
        state = {"obj_index": np.zeros(2, dtype=np.int64), "near_steps": np.zeros(2, dtype=np.int64)}
        return t.evaluate(state, bs, np.zeros(2, dtype=np.int64))

    everywhere, success, _, _ = evaluate()
    spared, _, _, _ = evaluate(skate_seated=False)
    assert success.tolist() == [True, False]
    np.testing.assert_allclose(spared - everywhere, [0.5 * skate[0], 0.0])


def test_envs_of_different_mjdata_layouts_step_as_if_each_were_alone():
    """Per-object models differ in layout (MuJoCo 4.2 sizes mjData by the furniture's
    static BVH); the env steps them in layout groups and must put every env's result
    back in its own row: each row equals that env's model stepped on its own."""
    import mujoco

    from simulation import humanoid as H
    from training.env import data_layout_key

    task = SitTask(objects_per_kind=2, clip_init_prob=0.0)
    env = BatchedEnv(task, MotionLibrary.from_dir(tags=("idle", "locomotion")), 12, nthread=2)
    assert len({data_layout_key(m) for m in env.models}) == len(env._groups)
    rng = np.random.default_rng(3)
    state = env.initial_state(rng)
    before = state.physics.copy()
    action = np.random.default_rng(4).normal(0.0, 0.3, (env.num_envs, 28))
    env.step(rng, state, action)
    after = env._out[:, -1]
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    for i, model in enumerate(env.models):
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, before[i], spec)
        data.ctrl[:] = H.action_to_target(action[i:i + 1])[0]
        for _ in range(H.SUBSTEPS):
            mujoco.mj_step(model, data)
        alone = np.empty(mujoco.mj_stateSize(model, spec))
        mujoco.mj_getState(model, data, alone, spec)
        np.testing.assert_allclose(after[i], alone, rtol=0, atol=1e-9, err_msg=f"env {i}")
    env.close()


def test_the_posture_term_s_height_is_the_walk_clips_root_height():
    from training.motion_lib import MotionLibrary
    from training.tasks.common import REFERENCE_WALK_HEIGHT

    clips = MotionLibrary.from_dir(tags=("locomotion",)).motions
    height = np.concatenate([m.qpos[:, 2] for m in clips]).mean()
    assert abs(height - REFERENCE_WALK_HEIGHT) < 0.005, height


def _walk_route(route, start: np.ndarray, centre: np.ndarray, step: float = 0.05, steps: int = 400) -> np.ndarray:
    """The points of a walk that takes `step`-long steps towards route(here)'s heading."""
    here, path = start.astype(float), [start.astype(float)]
    for _ in range(steps):
        heading, _ = route(here[None])
        to = heading[0] - here
        here = here + step * to / max(np.linalg.norm(to), 1e-9)
        path.append(here)
        if np.linalg.norm(here - centre) < 0.1:
            break
    return np.array(path)


def test_route_field_walks_round_a_chaise_deck_where_the_box_route_crosses_it():
    """route_field on a held-out chaise sofa: from 16 bearings 3.5 m out, the walk down
    the field reaches every place's centre and keeps 20 cm off every part until it is
    within the seat's own entry corridor; approach_route's footprint box, for the
    same starts, crosses some part on the way (what the field is for). In front of a
    plain chair the field heads straight for the seat, its length the distance
    (within the 8-connected grid's 8 %)."""
    from planner.grid import polygon_distance
    from simulation import upholstered as U
    from training.tasks.route_field import RouteFields, part_polygons
    from training.tasks.sit import ROUTE_CLEARANCE, SeatObject, approach_route, seat_frame_box

    piece = U.upholstered_split("test", 1, family="chaise_sofa")[0].build()
    objects = [SeatObject.at_origin(piece, place) for place in piece.seats]
    fields = RouteFields.build(objects, ROUTE_CLEARANCE)
    polygons = part_polygons(piece, np.zeros(3), 0.0)

    def clearance(points):
        return np.min([polygon_distance(points, p) for p in polygons], axis=0)

    def outside_entry(points, centre, facing, seat):
        """Points not in the seat's own entry strip (its width, out to 60 cm past its front)."""
        rel = points - centre
        u, v = rel @ facing, rel @ np.array([-facing[1], facing[0]])
        return ~((u <= seat.front_offset + 0.6) & (np.abs(v) <= seat.width / 2 + 0.1))

    box_crossings = 0
    for k, obj in enumerate(objects):
        centre, facing, box = seat_frame_box(obj)
        seat = obj.seat
        for bearing in np.linspace(0, 2 * np.pi, 16, endpoint=False):
            start = centre + 3.5 * np.array([np.cos(bearing), np.sin(bearing)])
            path = _walk_route(lambda xy: fields.route(np.array([k]), xy, centre[None]), start, centre)
            assert np.linalg.norm(path[-1] - centre) < 0.1, (k, bearing)
            outside = outside_entry(path, centre, facing, seat)
            assert clearance(path[outside]).min() > 0.2, (k, bearing)
            boxed = _walk_route(lambda xy: approach_route(xy, centre[None], facing[None], box[None],
                                                          np.ones(1, bool)), start, centre)
            outside = outside_entry(boxed, centre, facing, seat)
            box_crossings += bool(outside.any() and clearance(boxed[outside]).min() == 0.0)
    assert box_crossings > 0

    task = SitTask(objects_per_kind=1, clip_init_prob=0.0, route_reward=True, route_field=True)
    assert task._fields.fields.shape[0] == len(task.objects)
    k = next(i for i, o in enumerate(task.objects) if o.furniture.kind == "chair")
    centre, facing, _ = seat_frame_box(task.objects[k])
    ahead = centre + np.outer([1.0, 2.0, 3.0], facing)
    heading, length = task._fields.route(np.full(3, k), ahead, np.tile(centre, (3, 1)))
    to = (heading - ahead) / np.linalg.norm(heading - ahead, axis=1)[:, None]
    assert np.allclose(to @ facing, -1.0, atol=0.02)
    assert np.allclose(length, [1.0, 2.0, 3.0], rtol=0.08)


def test_walk_bound_of_the_sit_eval_goes_round_a_corner_sofa():
    """training.analysis.walk_bound: the eval's walks round a corner sofa are no
    shorter than the straight line, longest from behind, and take at least their
    length less the success radius over the speed."""
    from training.analysis.walk_bound import walk_bound

    out = walk_bound("corner_sofa", trials=48, seed=11, speed=1.5)
    assert out["walk_m"] >= out["straight_m"]
    starts = out["by_start"]
    assert starts["behind"]["walk_m"] > starts["behind"]["straight_m"] + 1.0
    assert starts["behind"]["walk_m"] > starts["front"]["walk_m"]
    assert out["walk_s"] >= (out["walk_m"] - 0.2) / 1.5 - 1e-6


def test_feet_up_term_is_zero_standing_and_grows_as_the_feet_leave_the_floor():
    """training.tasks.common.feet_up_term (the sit task's seated_feet_penalty): 0 for a
    standing reference frame, (lift - 2 cm) / 8 cm for the same pose lifted, 1 beyond."""
    from simulation import observations as O
    from training.tasks.common import FEET_DOWN_M, FEET_UP_SCALE, feet_up_term

    m = MotionLibrary.from_dir(tags=("idle",)).motions[0]
    q, v = m.qpos[:1].copy(), m.qvel()[:1]
    assert feet_up_term(O.body_states(q, v))[0] == pytest.approx(0.0, abs=1e-6)
    lifted = np.repeat(q, 3, axis=0)
    lifted[:, 2] += [0.05, 0.08, 0.3]
    got = feet_up_term(O.body_states(lifted, np.repeat(v, 3, axis=0)))
    want = np.clip((np.array([0.05, 0.08]) - FEET_DOWN_M) / FEET_UP_SCALE, 0, 1)
    assert np.allclose(got[:2], want, atol=0.01) and got[2] == pytest.approx(1.0)


def test_sit_target_offset_moves_the_target_and_the_eval_measures_against_it():
    """SitTask.target_offset: every object's target that far above its seat-top
    centre (the service's F.SIT_TARGET_OFFSET by default), and the demo goals
    (the discriminator's conditioning) built with it."""
    from simulation import furniture as F

    default = SitTask(objects_per_kind=1, clip_init_prob=0.0)
    high = SitTask(objects_per_kind=1, clip_init_prob=0.0, target_offset=0.10)  # to session 23
    for a, b in zip(default.objects, high.objects):
        top = a.seat.center[2]
        assert a.target[2] == pytest.approx(top + F.SIT_TARGET_OFFSET)
        assert b.target[2] == pytest.approx(top + 0.10)
        assert np.allclose(a.target[:2], b.target[:2])
    clip = default.clips[0]
    goal_default, goal_high = default.demo_goals(clip), high.demo_goals(clip)
    assert goal_default.shape == goal_high.shape and not np.allclose(goal_default, goal_high)


def test_sideways_travel_and_pelvis_tilt_terms_spare_the_reference_sits():
    """training.tasks.common: sideways or backwards root speed beyond the free band and
    pelvis tilt on foot cost; walking forward, a slow side step, a tilted pelvis
    seated and the sit reference clips (nearly) nothing; SitTask subtracts them by
    their weights."""
    from simulation import humanoid as H
    from simulation.observations import body_states
    from training.evaluate import REFERENCE_TAGS
    from training.tasks.common import (BACKWARDS_FREE, SIDEWAYS_FREE, TILT_FREE, TILT_SCALE, TRAVEL_SCALE,
                                       pelvis_tilt_term, sideways_travel_term)

    q = np.repeat(H.standing_qpos()[None], 5, axis=0)  # facing +x
    v = np.zeros((5, H.QVEL_SIZE))
    v[0, 0] = 1.2  # forward
    v[1, 1] = 0.5 * SIDEWAYS_FREE  # a slow side step
    v[2, 1] = -(SIDEWAYS_FREE + TRAVEL_SCALE)  # strafing right
    v[3, 0] = -(BACKWARDS_FREE + TRAVEL_SCALE)  # backing up
    q[4, 3:7] = [np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)]  # facing +y ...
    v[4, 1] = 1.2  # ... and walking there
    e1 = 1.0 - np.exp(-1.0)
    np.testing.assert_allclose(sideways_travel_term(body_states(q, v)), [0, 0, e1, e1, 0], atol=1e-9)
    tilt = TILT_FREE + TILT_SCALE
    q = np.repeat(H.standing_qpos()[None], 3, axis=0)
    q[1:, 3:7] = [np.cos(tilt / 2), np.sin(tilt / 2), 0.0, 0.0]  # rolled by `tilt`
    q[2, 2] = 0.5  # the same roll, seated
    np.testing.assert_allclose(pelvis_tilt_term(body_states(q, np.zeros((3, H.QVEL_SIZE)))), [0, e1, 0], atol=1e-9)
    lib = MotionLibrary.from_dir(tags=(REFERENCE_TAGS["sit"],))
    bs = body_states(np.concatenate([m.qpos for m in lib.motions]), np.concatenate([m.qvel() for m in lib.motions]))
    assert sideways_travel_term(bs).mean() < 0.02 and pelvis_tilt_term(bs).mean() < 0.02

    bs = body_states(q[:2], np.zeros((2, H.QVEL_SIZE)))
    state = lambda: {"obj_index": np.zeros(2, dtype=np.int64), "near_steps": np.zeros(2, dtype=np.int64)}
    plain, *_ = SitTask(objects_per_kind=1).evaluate(state(), bs, np.zeros(2, dtype=np.int64))
    weighted, *_ = SitTask(objects_per_kind=1, tilt_penalty=0.5, sideways_penalty=2.0).evaluate(
        state(), bs, np.zeros(2, dtype=np.int64))
    np.testing.assert_allclose(plain - weighted, 0.5 * pelvis_tilt_term(bs))


def test_walk_teacher_goal_heads_down_the_route_on_foot_and_far_from_the_seat():
    """SitTask.teacher_goal: the follow goal of a path from the root toward the
    reward's route point, speeding up from the root's own speed (here at rest) at
    teacher_accel, the first point the root itself; it applies on foot with more than
    teacher_min_distance of walk left, not near the seat nor seated."""
    from simulation import observations as O
    from training.tasks.common import PELVIS
    from training.tasks.sit import seat_frame_box

    task = SitTask(objects_per_kind=1, clip_init_prob=0.0, route_reward=True)
    task.build_models(3)
    qpos, qvel, _ = task.reset(np.random.default_rng(0), np.arange(3), MotionLibrary.from_dir(tags=("idle",)))
    sofa = [o.furniture.kind for o in task.objects].index("sofa")
    centre, facing, box = seat_frame_box(task.objects[sofa])
    across = np.array([-facing[1], facing[0]])
    roots = [centre + 3.0 * facing, centre + (box[0] - 1.5) * facing + 0.2 * across, centre + 0.8 * facing]
    bs = O.body_states(np.repeat(qpos[:1], 4, 0), np.repeat(qvel[:1], 4, 0))
    for i, xy in enumerate(roots + [roots[0]]):
        bs.pos[i, :, :2] += xy - bs.pos[i, PELVIS, :2]
    bs.pos[3, :, 2] -= 0.4  # seated height
    bs.linvel[:, PELVIS] = 0.0  # at rest
    info = {"obj_index": np.full(4, sofa)}
    goal, applies = task.teacher_goal(info, bs)
    assert goal.shape == (4, O.FOLLOW_GOAL_DIM)
    assert applies.tolist() == [True, True, False, False]
    pos, _, _, _ = task.object_arrays(info["obj_index"])
    way, _ = task.walk_route(info["obj_index"], bs.pos[:, PELVIS, :2], pos[:, :2])
    yaw = O.heading_yaw(bs.rot[:, PELVIS])
    points = goal.reshape(4, O.FOLLOW_POINTS, 2)
    t = 0.1 * np.arange(O.FOLLOW_POINTS)
    for i in range(2):
        c, s = np.cos(yaw[i]), np.sin(yaw[i])
        last = np.array([[c, -s], [s, c]]) @ points[i, -1]  # back to the world frame
        want = way[i] - bs.pos[i, PELVIS, :2]
        np.testing.assert_allclose(last / np.linalg.norm(last), want / np.linalg.norm(want), atol=1e-9)
        np.testing.assert_allclose(np.linalg.norm(points[i], axis=1), 0.5 * task.teacher_accel * t ** 2,
                                   atol=1e-9)
    # behind the sofa the path does not head for the seat through its back
    assert (way[1] - roots[1]) @ facing < 0.9 * np.linalg.norm(way[1] - roots[1])


def test_walk_teacher_term_pulls_the_sit_actor_to_the_follow_actor(tmp_path):
    """ppo.teacher_weight: every minibatch regresses the actor onto the follow
    checkpoint's actions where the task's teacher goal applies; the term falls as it
    trains, and a task without a teacher goal or a missing checkpoint is refused."""
    follow = _trainer(FollowTask(), ("locomotion", "idle"), tmp_path / "follow")
    with torch.no_grad():  # a teacher that always acts 0.5: far from a fresh actor's ~0
        for p in follow.actor.net.parameters():
            p.zero_()
        list(follow.actor.net.parameters())[-1].fill_(0.5)  # the output layer's bias
    follow.save()
    teacher = str(tmp_path / "follow" / "checkpoint.pt")
    task = SitTask(objects_per_kind=1, clip_init_prob=0.0, route_reward=True, start_distance=(2.5, 5.0))
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    env = BatchedEnv(task, lib, SMALL["num_envs"], nthread=1)
    cfg = AmpPpoConfig(**{**SMALL, "horizon": 8}, teacher_weight=50.0, teacher_checkpoint=teacher,
                       lr=3e-3, lr_bounds=(1e-5, 3e-3), desired_kl=100.0)  # steps as big as the term asks
    trainer = AmpPpo(cfg, env, task.demo_amp(lib), tmp_path / "run")
    trainer.train(iterations=16)
    log = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    log = [r for r in log if "teacher_loss" in r]  # the overlapped loop's first row only collected
    assert len(log) >= 4 and all(0.0 < r["teacher_share"] <= 1.0 for r in log)
    assert log[-1]["teacher_loss"] < 0.5 * log[0]["teacher_loss"]
    env.close()
    follow.env.close()
    with pytest.raises(ValueError, match="teacher_goal"):
        AmpPpo(AmpPpoConfig(**SMALL, teacher_weight=1.0, teacher_checkpoint=teacher),
               BatchedEnv(FollowTask(), lib, 4, nthread=1), lib.amp_transitions(), tmp_path / "run2")
    with pytest.raises(ValueError, match="teacher_checkpoint"):
        AmpPpo(AmpPpoConfig(**SMALL, teacher_weight=1.0, teacher_checkpoint=str(tmp_path / "none.pt")),
               BatchedEnv(SitTask(objects_per_kind=1), lib, 4, nthread=1), task.demo_amp(lib), tmp_path / "run3")


def test_walk_teacher_analysis_drives_the_held_out_sit_trials():
    """training.analysis.walk_teacher: the committed follow run's actor walks the sit
    eval's trials on the teacher's path, for as long as the teacher applies."""
    from training.analysis.walk_teacher import DEFAULT_TEACHER, teacher_walks

    r = teacher_walks(DEFAULT_TEACHER, trials=8, seed=11, speed=1.5, seconds=1.0)
    assert r["trials"] == 8 and 0.0 <= r["reached"] <= 1.0 and 0.0 <= r["fall_rate"] <= 1.0
    assert r["motion"]["contact_pairs"] > 0 and r["motion"]["skating_ratio"] is not None
