"""Policies from models/manifest.json: validation against the code, one session per
process, and actions from the real follow policy."""
from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from simulation import humanoid as H
from simulation import observations as O
from worker import policy as P

REPO = Path(__file__).resolve().parents[1]
MODELS = Path(os.environ.get("INTERSCENE_MODELS_DIR", REPO / "models"))


def _real_follow() -> tuple[Path, dict]:
    manifest = MODELS / "manifest.json"
    if not (MODELS / "follow.onnx").is_file() or not manifest.is_file():
        pytest.skip(f"{MODELS}/follow.onnx is not there yet (the follow policy is still training; "
                    "its first checkpoint writes it)")
    entry = json.loads(manifest.read_text())["policies"].get("follow")
    if entry is None:
        pytest.skip("models/manifest.json has no follow entry yet")
    return MODELS / "follow.onnx", entry


@pytest.fixture
def models_copy(tmp_path):
    """A models directory with the real follow policy and its manifest entry only."""
    d = tmp_path / "models"
    d.mkdir()
    for attempt in range(3):  # training rewrites the file, then the manifest: retry a read in between
        onnx, entry = _real_follow()
        shutil.copy(onnx, d / "follow.onnx")
        entry = dict(entry)
        try:
            P.validate_entry("follow", entry, d)  # the real entry itself is valid
            break
        except P.PolicyError as exc:
            if exc.field != "sha256" or attempt == 2:
                raise
            time.sleep(1.0)
    (d / "manifest.json").write_text(json.dumps({"version": 1, "policies": {"follow": entry}}))
    return d


def write_entry(d: Path, **changes) -> None:
    m = json.loads((d / "manifest.json").read_text())
    for k, v in changes.items():
        if v is None:
            m["policies"]["follow"].pop(k, None)
        else:
            m["policies"]["follow"][k] = v
    (d / "manifest.json").write_text(json.dumps(m))


def test_real_follow_policy_acts(models_copy):
    ps = P.PolicySet.load(models_copy, use_cache=False)
    pol = ps.get("follow")
    assert pol.obs_dim == O.CHARACTER_STATE_DIM + O.FOLLOW_GOAL_DIM and pol.action_dim == H.NUM_DOF
    bs = O.body_states(H.standing_qpos(0.5, -0.2, 0.3)[None], np.zeros((1, H.QVEL_SIZE)))
    traj = np.linspace([0.5, -0.2], [2.0, 0.5], 30)[None]
    obs = np.concatenate([O.character_state(bs), O.follow_goal(bs, O.future_points(traj, np.array([0])))],
                         axis=1).astype(np.float32)
    a = pol.act(obs)
    assert a.shape == (1, H.NUM_DOF) and a.dtype == np.float32
    assert np.isfinite(a).all() and np.abs(a).max() <= 1.0
    b = pol.act(np.repeat(obs, 3, axis=0))  # batches work and are deterministic
    np.testing.assert_allclose(b, np.repeat(a, 3, axis=0), atol=1e-5)
    # One row goes through the bound buffers: same answer as a plain run, and the
    # returned array is not the buffer the next call overwrites.
    rng = np.random.default_rng(0)
    rows = rng.normal(size=(4, pol.obs_dim))
    plain = pol.session.run(None, {pol.input_name: rows.astype(np.float32)})[0]
    one = [pol.act(rows[i:i + 1]) for i in range(4)]
    np.testing.assert_array_equal(np.concatenate(one), plain)
    assert one[0] is not one[1] and not np.array_equal(one[0], one[1])
    sess_opts = pol.session.get_session_options()
    assert sess_opts.intra_op_num_threads == 1
    assert pol.session.get_providers() == ["CPUExecutionProvider"]


def test_loaded_once_per_process_until_the_manifest_changes(models_copy):
    P.clear_cache()
    a = P.PolicySet.load(models_copy)
    assert P.PolicySet.load(models_copy) is a
    m = json.loads((models_copy / "manifest.json").read_text())
    m["policies"]["follow"]["note"] = "touched"
    (models_copy / "manifest.json").write_text(json.dumps(m, indent=1))
    b = P.PolicySet.load(models_copy)
    assert b is not a and b.get("follow").entry["note"] == "touched"


@pytest.mark.parametrize("field,value,words", [
    ("obs_dim", 250, "243-D observation"),
    ("observation_layout", [{"name": "character_state", "dim": 223}, {"name": "object_goal", "dim": 20}],
     "observation_layout"),
    ("action_scale", [1.0] * 28, "abdomen_x"),
    ("action_offset", [0.0] * 27, "27 values"),
    ("joint_names", list(reversed(H.JOINT_NAMES)), "index 0"),
    ("action_dim", 27, "28 actuators"),
    ("control_dt", 1 / 60, "worker steps"),
    ("sha256", "0" * 64, "does not match follow.onnx"),
    ("file", "missing.onnx", "not in"),
    ("obs_dim", None, "is missing"),
])
def test_tampered_entry_names_policy_and_field(models_copy, field, value, words):
    write_entry(models_copy, **{field: value})
    with pytest.raises(P.PolicyError) as e:
        P.PolicySet.load(models_copy, use_cache=False, retries=0)
    assert e.value.policy == "follow" and e.value.field == field
    msg = str(e.value)
    assert msg.startswith("follow policy in") and f"field {field!r}" in msg and words in msg, msg


def test_tampered_file_is_caught_by_its_hash(models_copy):
    data = bytearray((models_copy / "follow.onnx").read_bytes())
    data[-1] ^= 0xFF
    (models_copy / "follow.onnx").write_bytes(bytes(data))
    with pytest.raises(P.PolicyError) as e:
        P.PolicySet.load(models_copy, use_cache=False, retries=0)
    assert e.value.field == "sha256"


def test_missing_policy_and_missing_manifest(tmp_path):
    ps = P.PolicySet.load(tmp_path, use_cache=False)  # no manifest at all: no policies
    assert "follow" not in ps
    with pytest.raises(P.PolicyError) as e:
        ps.get("sit")
    assert str(e.value) == f"no sit policy in {tmp_path}/manifest.json"
    (tmp_path / "manifest.json").write_text('{"version": 1, "polic')  # half-written
    with pytest.raises(P.PolicyError) as e:
        P.PolicySet.load(tmp_path, use_cache=False, retries=1, retry_wait=0.01)
    assert e.value.field == "manifest"


def test_unknown_task_entry_is_refused(models_copy):
    m = json.loads((models_copy / "manifest.json").read_text())
    m["policies"]["dance"] = m["policies"]["follow"]
    (models_copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(P.PolicyError) as e:
        P.PolicySet.load(models_copy, use_cache=False)
    assert e.value.policy == "dance"


def test_expected_layouts_come_from_the_observation_module():
    assert P.expected_obs_dim("follow") == 243 and P.expected_obs_dim("sit") == 261
    assert P.expected_layout("getup") == [{"name": "character_state", "dim": 223}, {"name": "object_goal", "dim": 38}]
