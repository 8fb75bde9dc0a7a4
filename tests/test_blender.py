"""Blender opens our exports with its importers' default settings and puts the
character where the clip has it, in our own z-up world coordinates (the documented
axis convention). Skipped where Blender is not installed (Debian: apt-get install
blender python3-numpy); each import takes a few seconds.

The scripts run inside Blender (tests/blender_scripts/) and work around two
Blender 3.4 importer bugs on Python 3.11 / numpy 1.24: the BVH importer's
open(..., "rU") and the glTF importer's np.bool.
"""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from simulation import humanoid as H
from services.exports import clip_from_qpos, export_bytes, load_clip
from services.schemas import Scene

SCRIPTS = Path(__file__).resolve().parent / "blender_scripts"
BLENDER = shutil.which("blender")
pytestmark = pytest.mark.skipif(BLENDER is None, reason="Blender is not installed (apt-get install blender python3-numpy)")

SCENE = {"objects": [{"id": "chair_1", "kind": "chair", "pose": {"position": [2.3, 0.0, 0.0], "yaw_deg": 180.0}},
                     {"id": "crate", "kind": "box", "pose": {"position": [0.5, -1.2, 0.0], "yaw_deg": 30.0},
                      "size": [0.5, 0.5, 0.5]}],
         "character": {"position": [0.0, 0.0]}}


def _qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw])


@pytest.fixture(scope="module")
def clip():
    """75 frames: the character walks a curve, turning and tilting, every hinge moving."""
    n = 75
    rng = np.random.default_rng(5)
    t = np.arange(n) / 30.0
    q = np.zeros((n, H.QPOS_SIZE))
    q[:, 0] = 1.2 * t
    q[:, 1] = 0.3 * t * t
    q[:, 2] = 0.88 + 0.03 * np.sin(6 * t)
    for i in range(n):
        yaw, tilt = 0.8 * t[i], 0.25 * np.sin(2 * t[i])
        q[i, 3:7] = _qmul([np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)], [np.cos(tilt / 2), 0, np.sin(tilt / 2), 0])
    u = 0.5 + 0.5 * np.sin(rng.uniform(1, 3, H.NUM_DOF)[None] * t[:, None] + rng.uniform(0, 6, H.NUM_DOF)[None])
    q[:, 7:] = H.JOINT_LOWER + (H.JOINT_UPPER - H.JOINT_LOWER) * u
    return load_clip(clip_from_qpos(q, 30.0).to_npz_bytes())


def run_blender(script: str, args: list[str], tmp_path: Path) -> dict:
    out = tmp_path / f"{script}.json"
    r = subprocess.run([BLENDER, "-b", "--factory-startup", "--python", str(SCRIPTS / f"{script}.py"), "--",
                        *args[:1], str(out), *args[1:]], capture_output=True, text=True, timeout=180)
    assert r.returncode == 0 and out.is_file(), f"blender failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return json.loads(out.read_text())


def test_blender_imports_the_bvh(tmp_path, clip):
    path = tmp_path / "clip.bvh"
    path.write_bytes(export_bytes(clip, None, "bvh"))
    frames = [1, 30, clip.num_frames]
    rep = run_blender("import_bvh", [str(path), *map(str, frames)], tmp_path)
    assert sorted(rep["bones"]) == sorted(H.BODY_NAMES)
    assert rep["parents"] == {b.name: (H.BODIES[b.parent].name if b.parent >= 0 else None) for b in H.BODIES}
    assert rep["frame_range"] == [1.0, float(clip.num_frames)]
    assert rep["fps"] == pytest.approx(30.0, abs=1e-3)
    for f in frames:
        heads = rep["heads"][str(f)]
        for bi, name in enumerate(H.BODY_NAMES):
            # Blender's z-up world is ours: no axis change on the way in.
            assert np.allclose(heads[name], clip.body_pos[f - 1, bi], atol=1e-3), (f, name)


def test_blender_imports_the_glb(tmp_path, clip):
    path = tmp_path / "clip.glb"
    path.write_bytes(export_bytes(clip, Scene.model_validate(SCENE), "glb"))
    times = [0.0, 1.0, (clip.num_frames - 1) / 30.0]
    rep = run_blender("import_glb", [str(path), "30", *map(str, times)], tmp_path)
    objects = rep["objects"]
    assert set(H.BODY_NAMES) | {"chair_1", "crate", "floor"} == set(objects)
    assert all(objects[n] == "MESH" for n in H.BODY_NAMES)
    assert rep["parents"]["pelvis"] is None and rep["parents"]["left_shin"] == "left_thigh"
    assert rep["animated"] == sorted(H.BODY_NAMES)
    lo, hi = rep["frame_range"]
    assert hi - lo == clip.num_frames - 1
    for t in times:
        pos = rep["positions"][str(t)]
        f = int(round(t * 30))
        for bi, name in enumerate(H.BODY_NAMES):
            assert np.allclose(pos[name], clip.body_pos[f, bi], atol=1e-3), (t, name)
        assert np.allclose(pos["chair_1"], [2.3, 0.0, 0.0], atol=1e-6)
