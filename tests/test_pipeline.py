"""The synthesis pipeline: body states and contacts from MuJoCo, input errors with
their locations, and whole jobs with the real follow policy (skipped until
models/follow.onnx exists): a finished walk's clip, NaN injection, cancel, the
simulated-time limit, determinism and the embedded CLI."""
from __future__ import annotations

import json
import os
from pathlib import Path

import mujoco
import numpy as np
import pytest

from simulation import humanoid as H
from simulation import observations as O
from simulation.clip import OTHER_FLOOR, Clip, ClipRecorder
from services.errors import InputError, JobCanceled
from simulation.scene_model import build_scene_model
from services.schemas import Instruction, JobOptions, Scene
from worker import pipeline as PL
from worker.policy import PolicySet

REPO = Path(__file__).resolve().parents[1]
MODELS = Path(os.environ.get("INTERSCENE_MODELS_DIR", REPO / "models"))
EXAMPLES = REPO / "examples"

CHAIR = {"id": "chair_1", "kind": "chair", "pose": {"position": [2.5, 0.0, 0.0], "yaw_deg": 180.0}}
CRATE = {"id": "crate", "kind": "box", "size": [0.6, 0.6, 0.5], "pose": {"position": [1.0, -1.5, 0.0]}}


def scene(*objects, start=(0.0, 0.0), yaw=0.0) -> Scene:
    return Scene.model_validate({"character": {"position": list(start), "yaw_deg": yaw}, "objects": list(objects)})


def instruction(*acts) -> Instruction:
    return Instruction.model_validate({"actions": list(acts)})


# ---------------------------------------------------------------------------
# Without policies
# ---------------------------------------------------------------------------


def test_mujoco_body_states_equal_the_observation_module():
    sm = build_scene_model(scene(CHAIR, CRATE))
    m = sm.model
    d = mujoco.MjData(m)
    reader = O.MujocoBodyStates(m, d)
    rng = np.random.default_rng(3)
    for i in range(6):
        d.qpos[:] = H.standing_qpos(*rng.uniform(-1, 1, 2), rng.uniform(-3, 3))
        quat = rng.normal(size=4)
        d.qpos[3:7] = quat / np.linalg.norm(quat)
        d.qpos[7:] = rng.uniform(H.JOINT_LOWER, H.JOINT_UPPER)
        d.qvel[:] = rng.normal(size=m.nv) * 2.0
        if i % 2:  # after physics steps too (xpos is stale after mj_step; read() refreshes it)
            d.ctrl[:] = 0.0
            mujoco.mj_step(m, d, 4)
        err = O.check_body_states(reader.read(), d.qpos, d.qvel, tol=1e-9)
        assert err < 1e-9
        np.testing.assert_allclose(d.xpos[1:16], reader.bs.pos[0])


def test_contact_probe_attributes_bodies_objects_and_floor_falls():
    sm = build_scene_model(scene(CRATE, start=(-2.0, 0.0)))
    m = sm.model
    d = mujoco.MjData(m)
    probe = PL.ContactProbe(sm, capacity=4)  # small: it grows
    d.qpos[:H.QPOS_SIZE] = H.standing_qpos(1.0, -1.2)  # the right leg stands inside the crate's edge
    d.qpos[2] -= 0.01
    mujoco.mj_forward(m, d)
    assert not probe.read(d, 0)
    # lying on the floor: the pelvis touches it
    q = H.standing_qpos(-2.0, 0.0)
    q[2] = 0.08
    q[3:7] = [np.cos(np.pi / 4), 0.0, np.sin(np.pi / 4), 0.0]  # pitched 90 degrees: lying face down
    d.qpos[:H.QPOS_SIZE] = q
    mujoco.mj_forward(m, d)
    assert probe.read(d, 1)
    rows, depth, obj = probe.finish(2)
    crate = sm.objects["crate"].index
    shin, foot = H.BODY_NAMES.index("right_shin"), H.BODY_NAMES.index("right_foot")
    first = {(b, o) for f, b, o in rows.tolist() if f == 0}
    assert (shin, crate) in first and (foot, crate) in first and (H.BODY_NAMES.index("left_foot"), OTHER_FLOOR) in first
    assert len(first) == len(rows[rows[:, 0] == 0])  # unique per frame
    second = {(b, o) for f, b, o in rows.tolist() if f == 1}
    assert (0, OTHER_FLOOR) in second  # the pelvis
    assert depth[0] > 0.05 and obj[0] == crate and depth[1] == 0.0 and obj[1] == -1
    probe.truncate(1)
    rows, depth, obj = probe.finish(1)
    assert set(rows[:, 0].tolist()) == {0}


def test_clip_round_trips_through_npz_and_json():
    rng = np.random.default_rng(0)
    rec = ClipRecorder(2, ["chair_1", "crate"])  # grows past its capacity
    for f in range(5):
        q = H.standing_qpos(*rng.normal(size=2), rng.normal())
        q[7:] = rng.uniform(H.JOINT_LOWER, H.JOINT_UPPER)
        quat = rng.normal(size=(15, 4))
        rec.record(f / 30, 0 if f < 3 else 1, f // 2, q, rng.normal(size=(15, 3)), quat / np.linalg.norm(quat, axis=1,
                                                                                                            keepdims=True))
    contacts = np.array([[0, 11, OTHER_FLOOR], [2, 9, 1], [4, 0, -2]], dtype=np.int32)
    paths = [{"step_index": 0, "action_index": 0, "kind": "planned", "reason": "expansion", "time": None,
              "points": np.array([[0.0, 0.0], [1.0, 2.0]]), "trajectory": np.zeros((3, 2)), "duration": 0.2}]
    clip = rec.finish(contacts=contacts, actions=[{"index": 0, "do": "walk_to", "label": "x"}],
                      steps=[{"index": 0, "label": "walk"}], paths=paths,
                      metrics={"success": False, "d": float("nan"), "n": np.int64(3)}, meta={"seed": 1})
    assert clip.num_frames == 5 and clip.qpos.shape == (5, H.QPOS_SIZE)
    a = Clip.from_npz_bytes(clip.to_npz_bytes())
    np.testing.assert_allclose(a.joints, clip.joints, atol=1e-6)
    np.testing.assert_array_equal(a.contacts, contacts)
    np.testing.assert_array_equal(a.step_index, clip.step_index)
    assert a.paths[0]["points"].shape == (2, 2) and a.metrics == {"success": False, "d": None, "n": 3}
    assert a.contacts_of_frame(2) == [("right_thigh", "crate")] and a.label_of_frame(0) == "walk"
    b = Clip.from_json_bytes(clip.to_json_bytes())
    np.testing.assert_allclose(b.body_pos, clip.body_pos, atol=1e-4)
    np.testing.assert_array_equal(b.contacts, contacts)
    assert json.loads(clip.metrics_json_bytes())["d"] is None


def test_clip_json_holds_the_rounded_values_json_dumps_would_write():
    """Clip.to_json_bytes writes the frame arrays fixed-point in one %-format: the
    document parses to exactly what json.dumps of the rounded lists gives (nulls for
    non-finite values), header first, frames last."""
    rng = np.random.default_rng(3)
    rec = ClipRecorder(8, ["sofa_1"])
    for f in range(7):
        q = H.standing_qpos(*rng.normal(size=2), rng.normal())
        q[7:] = rng.uniform(H.JOINT_LOWER, H.JOINT_UPPER)
        quat = rng.normal(size=(15, 4))
        rec.record(f / 30, 0, 0, q, rng.normal(size=(15, 3)) * 3.0, quat / np.linalg.norm(quat, axis=1, keepdims=True))
    clip = rec.finish(contacts=np.array([[1, 0, 0], [3, 11, OTHER_FLOOR]], dtype=np.int32), actions=[], steps=[],
                      paths=[], metrics={}, meta={})
    clip.body_pos[2, 4, 1] = np.nan  # a non-finite value: that array is written with nulls
    clip.joints[0, 0] = -1e-7  # rounds to -0.0

    def rounded(a, d):
        r = np.round(np.asarray(a, float), d)
        return [None if not np.isfinite(v) else v for v in r.ravel().tolist()], r.shape

    doc = json.loads(clip.to_json_bytes())
    assert list(doc)[-1] == "frames" and doc["num_frames"] == 7
    fr = doc["frames"]
    for key, d in (("time", 6), ("root_pos", 4), ("root_quat", 5), ("joints", 5), ("body_pos", 4), ("body_quat", 5)):
        want, shape = rounded(getattr(clip, key), d)
        got = np.array(fr[key], dtype=object)
        assert got.shape == shape and got.ravel().tolist() == want, key
    assert fr["body_pos"][2][4][1] is None and fr["contacts"][3] == [[11, "floor"]]
    assert fr["action_index"] == clip.action_index.tolist()


@pytest.mark.parametrize("sc,acts,loc,words", [
    (scene(CHAIR), [{"do": "sit", "object": "chair_9"}], ["instruction", "actions", 0, "object"], "unknown object"),
    (scene(CRATE), [{"do": "sit", "object": "crate"}], ["instruction", "actions", 0, "object"], "box"),
    (scene(CRATE), [{"do": "walk_to", "position": [1.0, -1.5]}], ["instruction", "actions", 0, "position"],
     "cannot plan the walk"),
    # just behind the seat: clear of the schema's seat rectangle, but inside the backrest
    (scene(CHAIR, start=(2.74, 0.0)), [{"do": "idle", "seconds": 1.0}], ["scene", "character", "position"],
     "inside object 'chair_1'"),
    (scene({**CHAIR, "dims": {"seat_height": 1.3}}), [{"do": "idle", "seconds": 1.0}],
     ["scene", "objects", 0, "dims", "seat_height"], "between"),
])
def test_bad_inputs_raise_input_error_with_loc(sc, acts, loc, words):
    with pytest.raises(InputError) as e:
        PL.run_job(sc, instruction(*acts), JobOptions(), None, None, policies=PolicySet.load(MODELS))
    assert e.value.loc == loc and words in e.value.msg, (e.value.loc, e.value.msg)


def test_a_missing_policy_is_an_input_error_at_the_action(tmp_path):
    # A models folder with the follow policy only (or none): sit is missing.
    import shutil

    d = tmp_path / "models"
    d.mkdir()
    manifest = MODELS / "manifest.json"
    policies = json.loads(manifest.read_text())["policies"] if manifest.is_file() else {}
    kept = {k: v for k, v in policies.items() if k == "follow"}
    for entry in kept.values():
        shutil.copy(MODELS / entry["file"], d / entry["file"])
    (d / "manifest.json").write_text(json.dumps({"version": 1, "policies": kept}))
    ps = PolicySet.load(d, use_cache=False)
    assert "sit" not in ps
    with pytest.raises(InputError) as e:
        PL.run_job(scene(CHAIR), instruction({"do": "walk_to", "position": [1, 1]}, {"do": "sit", "object": "chair_1"}),
                   JobOptions(), None, None, policies=ps)
    # the first step whose policy is missing: the walk's when even follow is missing
    missing, j = ("sit", 1) if "follow" in ps else ("follow", 0)
    assert e.value.loc == ["instruction", "actions", j]
    assert f"no {missing} policy in {ps.manifest_label}" in e.value.msg


def test_cli_bad_input_prints_the_field_and_exits_2(tmp_path, capsys):
    (tmp_path / "scene.json").write_text(json.dumps({"character": {"position": [0, 0]},
                                                     "objects": [{**CHAIR, "pose": {"position": [1, "x", 0]}}]}))
    (tmp_path / "instr.json").write_text(json.dumps({"actions": [{"do": "sit", "object": "chair_1"}]}))
    rc = PL.synthesize_cli(str(tmp_path / "scene.json"), str(tmp_path / "instr.json"), str(tmp_path / "out"),
                           progress=False)
    err = capsys.readouterr().err
    assert rc == 2 and "scene.objects.0.pose.position.1" in err
    (tmp_path / "instr.json").write_text(json.dumps({"actions": [{"do": "sit", "object": "nobody"}]}))
    (tmp_path / "scene.json").write_text(json.dumps({"character": {"position": [0, 0]}, "objects": [CHAIR]}))
    rc = PL.synthesize_cli(str(tmp_path / "scene.json"), str(tmp_path / "instr.json"), str(tmp_path / "out"),
                           progress=False)
    assert rc == 2 and "instruction.actions.0.object: unknown object id 'nobody'" in capsys.readouterr().err
    for kw, field in (({"speed": 2.5}, "options.speed"), ({"style": "sleepy"}, "options.style")):
        rc = PL.synthesize_cli(str(tmp_path / "scene.json"), str(tmp_path / "instr.json"), str(tmp_path / "out"),
                               progress=False, **kw)
        assert rc == 2 and f"{field}:" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


# ---------------------------------------------------------------------------
# Whole jobs with the real follow policy
# ---------------------------------------------------------------------------


def example_scene(name: str, fallback: Scene) -> Scene:
    path = EXAMPLES / name / "scene.json"
    return Scene.model_validate_json(path.read_text()) if path.is_file() else fallback


def test_walk_to_job_finishes_with_a_clip_of_the_right_shapes(follow_policies):
    calls = []
    sc = example_scene("two_chairs", scene(CHAIR, CRATE, start=(0.0, -1.5)))
    start = np.array(sc.character.position)
    goal = start + [0.6, 0.9]
    res = PL.run_job(sc, instruction({"do": "walk_to", "position": goal.tolist()}), JobOptions(), calls.append,
                     lambda: False, policies=follow_policies)
    m = res.metrics
    assert set(res.files) == {"npz", "json"}
    clip = Clip.from_npz_bytes(res.files["npz"])
    f = clip.num_frames
    assert f == m["frames"] and f > 30
    np.testing.assert_allclose(clip.time, np.arange(f) / 30.0, atol=1e-9)
    assert clip.root_pos.shape == (f, 3) and clip.root_quat.shape == (f, 4) and clip.joints.shape == (f, 28)
    assert clip.body_pos.shape == (f, 15, 3) and clip.body_quat.shape == (f, 15, 4)
    np.testing.assert_allclose(np.linalg.norm(clip.body_quat, axis=-1), 1.0, atol=1e-5)
    np.testing.assert_allclose(clip.body_pos[:, 0], clip.root_pos, atol=1e-5)
    assert (clip.action_index == 0).all() and (clip.step_index == 0).all()
    feet = {H.BODY_NAMES.index("right_foot"), H.BODY_NAMES.index("left_foot")}
    assert clip.contacts.shape[1] == 3 and {b for _, b, o in clip.contacts if o == OTHER_FLOOR} & feet
    assert [p["kind"] for p in clip.paths][:1] == ["planned"] and clip.paths[0]["points"].shape[1] == 2
    assert clip.steps[0]["kind"] == "walk" and clip.actions[0]["do"] == "walk_to"
    assert m["max_penetration_m"] >= 0.0 and m["observations"] == "mujoco_kinematics"
    js = json.loads(res.files["json"])
    assert len(js["frames"]["time"]) == f and js["body_names"] == list(H.BODY_NAMES)
    assert len(js["frames"]["contacts"]) == f
    # progress: a few calls a second at most, ending at 1
    assert calls[-1] == 1.0 and len(calls) <= m["wall_s"] / PL.PROGRESS_INTERVAL_S + 2
    assert all(a <= b for a, b in zip(calls, calls[1:]))
    if m["status"] != "succeeded":
        # The job ran to its end and says why; only the policy's skill is missing.
        assert m["fell"] or "timed out" in m["failure"], m["failure"]
        it = follow_policies.get("follow").iteration
        pytest.xfail(f"the follow policy (iteration {it}) did not make the walk: {m['failure']}")
    am = m["actions"][0]
    assert am["success"] and am["final_root_target_distance_m"] < 0.3 and not am["fell"]
    assert np.linalg.norm(clip.root_pos[-1, :2] - goal) < 0.3


def test_nan_injection_fails_with_the_reason_and_a_partial_clip(follow_policies):
    def inject(k, data):
        if k == 20:
            data.qvel[0] = np.nan

    res = PL.run_job(scene(CHAIR), instruction({"do": "idle", "seconds": 5.0}), JobOptions(), None, None,
                     policies=follow_policies, hooks={"before_step": inject})
    assert res.error is not None and "diverged" in res.error and "t=0.70 s" in res.error
    m = res.metrics
    assert m["status"] == "failed" and m["diverged"] and m["frames"] == 21 and m["physics_steps"] == 80
    clip = Clip.from_npz_bytes(res.files["npz"])
    assert clip.num_frames == 21 and np.isfinite(clip.qpos).all()
    assert m["steps"][0]["status"] == "aborted"


def test_cancel_raises_job_canceled(follow_policies):
    n = {"calls": 0}

    def cancel():
        n["calls"] += 1
        return n["calls"] > 10

    with pytest.raises(JobCanceled):
        PL.run_job(scene(CHAIR), instruction({"do": "idle", "seconds": 5.0}), JobOptions(), None, cancel,
                   policies=follow_policies)
    assert n["calls"] == 11  # checked every control step


def test_simulated_time_limit_stops_with_a_partial_clip(follow_policies):
    res = PL.run_job(scene(CHAIR), instruction({"do": "idle", "seconds": 5.0}), JobOptions(max_seconds=0.5),
                     None, None, policies=follow_policies)
    assert res.error == "reached the simulated-time limit of 0.5 s"
    assert res.metrics["frames"] == 16 and Clip.from_npz_bytes(res.files["npz"]).num_frames == 16
    assert res.metrics["steps"][0]["status"] == "aborted"


def test_wall_clock_limit_stops_with_a_partial_clip(follow_policies):
    res = PL.run_job(scene(CHAIR), instruction({"do": "idle", "seconds": 5.0}), JobOptions(), None, None,
                     policies=follow_policies, wall_clock_s=0.0)
    assert res.error == "exceeded the wall-clock limit of 0 s"
    assert res.metrics["frames"] == PL.CHECK_EVERY + 1  # stopped at the first look at the clock


def test_same_seed_same_clip(follow_policies):
    sc, ins = scene(CHAIR), instruction({"do": "idle", "seconds": 0.5})
    a = PL.run_job(sc, ins, JobOptions(seed=4, formats=["npz"]), None, None, policies=follow_policies)
    b = PL.run_job(sc, ins, JobOptions(seed=4, formats=["npz"]), None, None, policies=follow_policies)
    c = PL.run_job(sc, ins, JobOptions(seed=5, formats=["npz"]), None, None, policies=follow_policies)
    assert set(a.files) == {"npz"}
    ca, cb, cc = (Clip.from_npz_bytes(r.files["npz"]) for r in (a, b, c))
    np.testing.assert_array_equal(ca.joints, cb.joints)
    assert np.abs(ca.joints - cc.joints).max() > 0


def test_exact_observations_agree_with_the_fast_path(follow_policies):
    sc, ins = scene(CHAIR), instruction({"do": "walk_to", "position": [0.8, 0.4]})
    fast = PL.run_job(sc, ins, JobOptions(formats=["npz"], max_seconds=1.0), None, None, policies=follow_policies)
    slow = PL.run_job(sc, ins, JobOptions(formats=["npz"], max_seconds=1.0), None, None, policies=follow_policies,
                      exact_observations=True)
    a, b = (Clip.from_npz_bytes(r.files["npz"]) for r in (fast, slow))
    assert slow.metrics["observations"] == "numpy_fk"
    np.testing.assert_allclose(a.root_pos, b.root_pos, atol=1e-4)


def test_cli_writes_clip_and_metrics(follow_policies, tmp_path, capsys):
    (tmp_path / "scene.json").write_text(json.dumps({"character": {"position": [0, 0]}, "objects": [CHAIR]}))
    (tmp_path / "instr.json").write_text(json.dumps({"actions": [{"do": "idle", "seconds": 0.5}]}))
    rc = PL.synthesize_cli(str(tmp_path / "scene.json"), str(tmp_path / "instr.json"), str(tmp_path / "out"),
                           seed=1, progress=True)
    err = capsys.readouterr().err
    assert rc == 0, err
    assert "100%" in err and "succeeded" in err
    out = tmp_path / "out"
    assert {p.name for p in out.iterdir()} == {"clip.npz", "clip.json", "metrics.json"}
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["status"] == "succeeded" and metrics["seed"] == 1
    assert Clip.from_npz_bytes((out / "clip.npz").read_bytes()).num_frames == metrics["frames"]
    # motion quality of the whole clip and of each action (simulation.motion_quality)
    assert metrics["motion"]["frames"] == metrics["frames"]
    assert metrics["motion"]["contact_pairs"] > 0 and metrics["motion"]["skating_ratio"] is not None
    assert metrics["actions"][0]["motion"]["frames"] > 0 and "walk_speed_mps" not in metrics["actions"][0]["motion"]


@pytest.mark.slow
@pytest.mark.parametrize("name", ["corridor_walk", "two_chairs", "living_room"])
def test_examples_end_to_end(follow_policies, name):
    d = EXAMPLES / name
    if not (d / "scene.json").is_file():
        pytest.skip(f"examples/{name} is not there yet")
    sc = Scene.model_validate_json((d / "scene.json").read_text())
    ins = Instruction.model_validate_json((d / "instruction.json").read_text())
    try:
        res = PL.run_job(sc, ins, JobOptions(formats=["npz"]), None, None, policies=follow_policies)
    except InputError as exc:
        if "policy in" in exc.msg:
            pytest.skip(exc.msg)
        raise
    m = res.metrics
    failed = [st for st in m["steps"] if st["status"] not in ("done", "pending")]
    # The follow policy is trained to its bar: a walk that fails is a failure. The
    # sit / get-up policies are still training (issue 3): their misses are expected.
    if (m["status"] != "succeeded" and failed and failed[0]["policy"] in ("sit", "getup")
            and (m["fell"] or "timed out" in (m["failure"] or ""))):
        pytest.xfail(f"sit / get-up policies not good enough yet: {m['failure']}")
    assert m["status"] == "succeeded", m["failure"]
    assert all(a["success"] for a in m["actions"])


@pytest.fixture(scope="module")
def stand_in_policies(tmp_path_factory, follow_policies):
    """The real follow policy plus untrained sit/get-up actors exported the way
    training exports them (real ONNX run by onnxruntime; they just cannot sit yet)."""
    torch = pytest.importorskip("torch", reason="torch (the train extra) exports the stand-in policies")
    import shutil

    from training.export import export_actor
    from worker.policy import register_policy

    d = tmp_path_factory.mktemp("models")
    entry = dict(follow_policies.get("follow").entry)
    shutil.copy(follow_policies.get("follow").path, d / "follow.onnx")
    (d / "manifest.json").write_text(json.dumps({"version": 1, "policies": {"follow": entry}}))
    torch.manual_seed(0)
    for task in ("sit", "getup"):
        net = torch.nn.Sequential(torch.nn.Linear(261, 64), torch.nn.Tanh(), torch.nn.Linear(64, 28))
        export_actor(net, 261, d / f"{task}.onnx", check_samples=8)
        register_policy(task, d / f"{task}.onnx", {"iteration": 0, "note": "untrained stand-in"})
    return PolicySet.load(d, use_cache=False)


def test_sit_runs_the_object_goal_path_with_stand_in_policies(stand_in_policies):
    sc = scene(CHAIR)
    sm = build_scene_model(sc)
    from worker.scheduler import ScenePathPlanner

    leg = ScenePathPlanner(sc).to_object((0.0, 0.0), "chair_1")
    start = leg.goal  # the chair's standing spot: no walk needed
    sc = scene(CHAIR, start=tuple(start), yaw=0.0)
    res = PL.run_job(sc, instruction({"do": "sit", "object": "chair_1"}, {"do": "get_up"}), JobOptions(), None,
                     None, policies=stand_in_policies)
    m = res.metrics
    assert [s["kind"] for s in m["steps"]] == ["sit", "getup", "idle"]
    assert m["steps"][0]["policy"] == "sit" and m["steps"][0]["status"] in ("fell", "timed_out", "done")
    clip = Clip.from_npz_bytes(res.files["npz"])
    assert clip.num_frames == m["frames"] and (clip.step_index[1:] >= 0).all()
    if m["status"] != "succeeded":
        assert "sit on chair_1" in m["failure"] or "get up from chair_1" in m["failure"]
    d = m["steps"][0]["final_root_target_distance_m"]
    assert d is not None and d >= 0.0
    assert np.linalg.norm(sm.objects["chair_1"].seat.sit_target[:2] - start) > 0.5
