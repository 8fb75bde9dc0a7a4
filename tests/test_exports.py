"""Clip exports (services.exports): BVH read back by an independent parser and
forward kinematics, GLB parsed back and checked structurally (and by the Khronos
gltf-validator when it is installed), MP4 frame count / duration from its own
boxes and a decoded frame; the CLI (`interscene export`, `synthesize --formats`)
and the API's converted downloads.

Ground truth for body positions is MuJoCo's own kinematics of the clip's qpos.
"""
from __future__ import annotations

import json
import math
import os
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

import services  # noqa: F401  (sets MUJOCO_GL=egl before mujoco loads)
import mujoco
from simulation import humanoid as H
from services.exports import EXPORT_FORMATS, ExportError, clip_from_qpos, export_bytes, load_clip, write_formats
from services.schemas import Scene

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"

SCENE = {
    "objects": [
        {"id": "chair_1", "kind": "chair", "pose": {"position": [2.3, 0.0, 0.0], "yaw_deg": 180.0}},
        {"id": "sofa_1", "kind": "sofa", "pose": {"position": [0.5, 2.5, 0.0], "yaw_deg": -90.0}},
        {"id": "wall", "kind": "box", "pose": {"position": [1.0, -1.6, 0.0], "yaw_deg": 10.0}, "size": [5.0, 0.1, 2.5]},
    ],
    "character": {"position": [0.0, 0.0]},
}


# ---------------------------------------------------------------------------
# Test motions
# ---------------------------------------------------------------------------


def _quat_axis_angle(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def _qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw])


def tumbling_qpos(frames: int = 150, seed: int = 0) -> np.ndarray:
    """Every hinge swept through its range and a root that spins, pitches through
    +-90 degrees (Euler gimbal lock on the way, one frame exactly on it) and rolls."""
    rng = np.random.default_rng(seed)
    t = np.arange(frames) / 30.0
    q = np.zeros((frames, H.QPOS_SIZE))
    q[:, 0] = 0.8 * t
    q[:, 1] = 0.5 * np.sin(0.7 * t)
    q[:, 2] = 0.9 + 0.1 * np.sin(2.0 * t)
    t_lock = t[frames // 2]
    for i in range(frames):
        yaw = 2.5 * t[i]
        # Through +-90 degrees of pitch; exactly 90 at the middle frame.
        pitch = 2.0 * math.sin(1.3 * (t[i] - t_lock) + math.asin(math.pi / 4))
        roll = 0.6 * math.sin(3.1 * t[i])
        r = _qmul(_quat_axis_angle([0, 0, 1], yaw), _qmul(_quat_axis_angle([0, 1, 0], pitch),
                                                         _quat_axis_angle([1, 0, 0], roll)))
        q[i, 3:7] = r
    lo, hi = H.JOINT_LOWER, H.JOINT_UPPER
    phase = rng.uniform(0, 2 * np.pi, H.NUM_DOF)
    freq = rng.uniform(0.5, 2.0, H.NUM_DOF)
    u = 0.5 + 0.5 * np.sin(freq[None] * t[:, None] * 2 * np.pi / 3 + phase[None])
    q[:, 7:] = lo + (hi - lo) * u
    return q


def walking_qpos(frames: int = 60) -> np.ndarray:
    """A character stepping along +x with swinging arms and legs (for renders)."""
    t = np.arange(frames) / 30.0
    q = np.repeat(H.standing_qpos()[None], frames, axis=0)
    q[:, 0] = 1.0 * t
    s = np.sin(2 * np.pi * 1.0 * t)
    j = {n: i for i, n in enumerate(H.JOINT_NAMES)}
    q[:, 7 + j["right_hip_y"]] = -0.4 * s
    q[:, 7 + j["left_hip_y"]] = 0.4 * s
    q[:, 7 + j["right_knee"]] = 0.5 * np.maximum(s, 0)
    q[:, 7 + j["left_knee"]] = 0.5 * np.maximum(-s, 0)
    q[:, 7 + j["right_shoulder_y"]] = 0.4 * s
    q[:, 7 + j["left_shoulder_y"]] = -0.4 * s
    q[:, 7 + j["right_elbow"]] = -0.3
    q[:, 7 + j["left_elbow"]] = -0.3
    return q


def walking_clip(frames: int = 60):
    n = frames
    step = np.where(np.arange(n) < n // 2, 0, 1)
    steps = [{"index": 0, "kind": "walk", "action_index": 0, "label": "walk", "object": None},
             {"index": 1, "kind": "sit", "action_index": 1, "label": "sit on chair_1", "object": "chair_1"}]
    paths = [{"step_index": 0, "action_index": 0, "kind": "walk", "time": 0.0,
              "points": np.array([[0.0, 0.0], [1.5, 0.2]]), "trajectory": np.zeros((0, 2))}]
    return clip_from_qpos(walking_qpos(n), 30.0, steps=steps, paths=paths, step_index=step, action_index=step,
                          objects=["chair_1", "sofa_1", "wall"])


def mujoco_body_pos(qpos: np.ndarray) -> np.ndarray:
    """(F, 15, 3) body positions from MuJoCo's kinematics: the ground truth."""
    m = H.build_model()
    d = mujoco.MjData(m)
    out = np.empty((len(qpos), H.NUM_BODIES, 3))
    for i, q in enumerate(qpos):
        d.qpos[:] = q
        mujoco.mj_kinematics(m, d)
        out[i] = d.xpos[1:1 + H.NUM_BODIES]
    return out


@pytest.fixture(scope="module")
def tumbling():
    q = tumbling_qpos()
    clip = clip_from_qpos(q, 30.0)
    # Like a real clip: float32 on the way through npz.
    clip = load_clip(clip.to_npz_bytes())
    return clip, mujoco_body_pos(clip.qpos)


# ---------------------------------------------------------------------------
# BVH: an independent reader
# ---------------------------------------------------------------------------


def parse_bvh(text: str) -> dict:
    """Joints (name, parent, offset, channels, end site), frames (F, C), frame time."""
    tokens = text.split()
    pos = 0
    joints: list[dict] = []

    def take():
        nonlocal pos
        pos += 1
        return tokens[pos - 1]

    def joint(parent: int):
        name = take()
        me = len(joints)
        joints.append({"name": name, "parent": parent, "offset": None, "channels": [], "end": None})
        assert take() == "{"
        while True:
            tok = take()
            if tok == "OFFSET":
                joints[me]["offset"] = np.array([float(take()) for _ in range(3)])
            elif tok == "CHANNELS":
                joints[me]["channels"] = [take() for _ in range(int(take()))]
            elif tok == "JOINT":
                joint(me)
            elif tok == "End":
                assert take() == "Site" and take() == "{" and take() == "OFFSET"
                joints[me]["end"] = np.array([float(take()) for _ in range(3)])
                assert take() == "}"
            elif tok == "}":
                return
            else:
                raise AssertionError(f"unexpected token {tok!r}")

    assert take() == "HIERARCHY" and take() == "ROOT"
    joint(-1)
    assert take() == "MOTION" and take() == "Frames:"
    n = int(take())
    assert take() == "Frame" and take() == "Time:"
    frame_time = float(take())
    width = sum(len(j["channels"]) for j in joints)
    values = np.array([float(v) for v in tokens[pos:]])
    assert values.size == n * width, (values.size, n, width)
    return {"joints": joints, "frames": values.reshape(n, width), "frame_time": frame_time}


def _rot(axis: str, deg: np.ndarray) -> np.ndarray:
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    m = np.zeros(a.shape + (3, 3))
    if axis == "X":
        m[..., 0, 0] = 1
        m[..., 1, 1], m[..., 1, 2], m[..., 2, 1], m[..., 2, 2] = c, -s, s, c
    elif axis == "Y":
        m[..., 1, 1] = 1
        m[..., 0, 0], m[..., 0, 2], m[..., 2, 0], m[..., 2, 2] = c, s, -s, c
    else:
        m[..., 2, 2] = 1
        m[..., 0, 0], m[..., 0, 1], m[..., 1, 0], m[..., 1, 1] = c, -s, s, c
    return m


def bvh_fk(bvh: dict) -> tuple[list[str], np.ndarray]:
    """World joint positions (F, J, 3) in the file's frame: rotations compose in
    channel order, a child sits at parent + parent_rot @ offset."""
    frames = bvh["frames"]
    n = frames.shape[0]
    joints = bvh["joints"]
    pos = np.zeros((n, len(joints), 3))
    rot = np.zeros((n, len(joints), 3, 3))
    col = 0
    for ji, j in enumerate(joints):
        local = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
        trans = np.zeros((n, 3))
        for ch in j["channels"]:
            v = frames[:, col]
            col += 1
            if ch.endswith("position"):
                trans[:, "XYZ".index(ch[0])] = v
            else:
                local = local @ _rot(ch[0], v)
        if j["parent"] < 0:
            pos[:, ji] = j["offset"] + trans
            rot[:, ji] = local
        else:
            p = j["parent"]
            pos[:, ji] = pos[:, p] + rot[:, p] @ j["offset"] + trans
            rot[:, ji] = rot[:, p] @ local
    return [j["name"] for j in joints], pos


def y_up_to_ours(p: np.ndarray) -> np.ndarray:
    """The documented convention: file (X, Y, Z) = our (x, z, -y)."""
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], axis=-1)


@pytest.mark.parametrize("scale", [1.0, 100.0])
def test_bvh_round_trip_matches_mujoco_body_positions(tumbling, scale):
    clip, truth = tumbling
    text = export_bytes(clip, None, "bvh", scale=scale).decode()
    bvh = parse_bvh(text)
    names, pos = bvh_fk(bvh)
    assert names == list(H.BODY_NAMES)
    assert bvh["frames"].shape[0] == clip.num_frames
    assert bvh["frame_time"] == pytest.approx(1 / 30, abs=1e-7)
    ours = y_up_to_ours(pos) / scale
    err = np.linalg.norm(ours - truth, axis=-1)
    assert err.max() < 0.01, f"max FK error {err.max():.4f} m at {np.unravel_index(err.argmax(), err.shape)}"
    assert err.max() < 1e-4  # in practice: float32 input and 6 decimals in the file
    # The clip's own recorded body positions agree too.
    assert np.abs(ours - clip.body_pos).max() < 1e-4


def test_bvh_structure_channels_and_end_sites(tumbling):
    clip, _ = tumbling
    bvh = parse_bvh(export_bytes(clip, None, "bvh").decode())
    joints = bvh["joints"]
    assert len(joints) == 15
    root = joints[0]
    assert root["name"] == "pelvis" and root["parent"] == -1
    assert root["channels"] == ["Xposition", "Yposition", "Zposition", "Xrotation", "Zrotation", "Yrotation"]
    assert np.allclose(root["offset"], 0)
    for j in joints[1:]:
        assert j["channels"] == ["Xrotation", "Zrotation", "Yrotation"], j["name"]
        assert H.BODY_NAMES[H.BODIES[H.BODY_NAMES.index(j["name"])].parent] == joints[j["parent"]]["name"]
        # Offsets are the character's own, turned y up.
        off = H.BODY_OFFSETS[H.BODY_NAMES.index(j["name"])]
        assert np.allclose(j["offset"], [off[0], off[2], -off[1]], atol=1e-6)
    ends = sorted(j["name"] for j in joints if j["end"] is not None)
    assert ends == sorted(["head", "right_hand", "left_hand", "right_foot", "left_foot"])
    # Hinge angles are carried exactly: a 3-DoF joint's (a, b, c) is (X, -Z, Y).
    col = {}
    c = 0
    for j in joints:
        col[j["name"]] = c
        c += len(j["channels"])
    k = H.JOINT_NAMES.index("right_hip_x")
    x, z, y = bvh["frames"][:, col["right_thigh"]:col["right_thigh"] + 3].T
    assert np.allclose(np.radians(x), clip.joints[:, k], atol=1e-5)
    assert np.allclose(np.radians(-z), clip.joints[:, k + 1], atol=1e-5)
    assert np.allclose(np.radians(y), clip.joints[:, k + 2], atol=1e-5)
    knee = H.JOINT_NAMES.index("left_knee")
    x, z, y = bvh["frames"][:, col["left_shin"]:col["left_shin"] + 3].T
    assert np.allclose(x, 0) and np.allclose(y, 0) and np.allclose(np.radians(-z), clip.joints[:, knee], atol=1e-5)



def test_bvh_root_angles_are_continuous():
    """A character turning three times on the spot (tilting a little): the root's
    Euler angles keep counting instead of wrapping at +-180 degrees."""
    q = np.repeat(H.standing_qpos()[None], 200, axis=0)
    t = np.arange(200) / 30.0
    for i in range(200):
        q[i, 3:7] = _qmul(_quat_axis_angle([0, 0, 1], 2.9 * t[i]), _quat_axis_angle([1, 0.3, 0], 0.2 * math.sin(t[i])))
    clip = clip_from_qpos(q, 30.0)
    bvh = parse_bvh(export_bytes(clip, None, "bvh").decode())
    root_rot = bvh["frames"][:, 3:6]
    assert np.ptp(root_rot[:, 2]) > 3 * 360 * 0.9
    assert np.abs(np.diff(root_rot, axis=0)).max() < 10.0
    _, pos = bvh_fk(bvh)
    assert np.abs(y_up_to_ours(pos) - mujoco_body_pos(clip.qpos)).max() < 1e-4


def test_bvh_partial_clip_stops_at_the_first_non_finite_frame(tumbling):
    clip, _ = tumbling
    bad = load_clip(clip.to_npz_bytes())
    bad.joints[40:, 3] = np.nan
    bvh = parse_bvh(export_bytes(bad, None, "bvh").decode())
    assert bvh["frames"].shape[0] == 40
    bad.root_pos[0, 0] = np.inf
    with pytest.raises(ExportError, match="first frame"):
        export_bytes(bad, None, "bvh")


# ---------------------------------------------------------------------------
# GLB
# ---------------------------------------------------------------------------

_COMPONENTS = {5126: ("<f4", 4), 5125: ("<u4", 4), 5123: ("<u2", 2), 5121: ("u1", 1)}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def read_glb(data: bytes) -> tuple[dict, bytes]:
    magic, version, total = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2 and total == len(data)
    jlen, jtype = struct.unpack_from("<I4s", data, 12)
    assert jtype == b"JSON" and jlen % 4 == 0
    doc = json.loads(data[20:20 + jlen])
    off = 20 + jlen
    blen, btype = struct.unpack_from("<I4s", data, off)
    assert btype == b"BIN\x00" and off + 8 + blen == total
    return doc, data[off + 8:off + 8 + blen]


def accessor_array(doc: dict, binary: bytes, index: int) -> np.ndarray:
    acc = doc["accessors"][index]
    bv = doc["bufferViews"][acc["bufferView"]]
    dtype, size = _COMPONENTS[acc["componentType"]]
    width = _WIDTH[acc["type"]]
    start = bv.get("byteOffset", 0) + acc.get("byteOffset", 0)
    stride = bv.get("byteStride", size * width)
    assert stride == size * width  # tightly packed is what we write
    length = acc["count"] * stride
    assert start + length <= bv.get("byteOffset", 0) + bv["byteLength"]
    a = np.frombuffer(binary, dtype=dtype, count=acc["count"] * width, offset=start)
    return a.reshape(acc["count"], width) if width > 1 else a


def _quat_xyzw_to_mat(q: np.ndarray) -> np.ndarray:
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def check_glb(data: bytes, clip, n_objects: int) -> tuple[dict, bytes]:
    doc, binary = read_glb(data)
    assert doc["asset"]["version"] == "2.0"
    assert doc["buffers"] == [{"byteLength": len(binary)}]
    for bv in doc["bufferViews"]:
        assert bv["buffer"] == 0 and bv.get("byteOffset", 0) + bv["byteLength"] <= len(binary)
        assert bv.get("byteOffset", 0) % 4 == 0
    for i, acc in enumerate(doc["accessors"]):
        accessor_array(doc, binary, i)  # in range
    nodes = doc["nodes"]
    names = [n.get("name") for n in nodes]
    # Meshes: POSITION with true bounds, indices in range.
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            pa = doc["accessors"][prim["attributes"]["POSITION"]]
            assert "min" in pa and "max" in pa
            p = accessor_array(doc, binary, prim["attributes"]["POSITION"])
            assert np.allclose(p.min(axis=0), pa["min"], atol=1e-6) and np.allclose(p.max(axis=0), pa["max"], atol=1e-6)
            idx = accessor_array(doc, binary, prim["indices"])
            assert idx.max() < len(p) and len(idx) % 3 == 0
            nrm = accessor_array(doc, binary, prim["attributes"]["NORMAL"])
            assert np.allclose(np.linalg.norm(nrm, axis=1), 1, atol=1e-4)
    # Scene graph: every node reachable once from the scene roots.
    seen = []

    def walk(i):
        seen.append(i)
        for c in nodes[i].get("children", []):
            walk(c)

    for r in doc["scenes"][doc["scene"]]["nodes"]:
        walk(r)
    assert sorted(seen) == list(range(len(nodes)))
    assert len(nodes) == 15 + n_objects + 1  # bodies, objects, floor
    # Animation: channels on existing nodes, monotonic times with bounds, unit quaternions.
    (anim,) = doc["animations"]
    animated = set()
    for ch in anim["channels"]:
        node = ch["target"]["node"]
        assert 0 <= node < len(nodes) and ch["target"]["path"] in ("translation", "rotation")
        animated.add(node)
        s = anim["samplers"][ch["sampler"]]
        assert s["interpolation"] == "LINEAR"
        ta = doc["accessors"][s["input"]]
        assert "min" in ta and "max" in ta and ta["type"] == "SCALAR" and ta["componentType"] == 5126
        t = accessor_array(doc, binary, s["input"])
        assert (np.diff(t) > 0).all() and t[0] == pytest.approx(ta["min"][0]) and t[-1] == pytest.approx(ta["max"][0])
        out = accessor_array(doc, binary, s["output"])
        assert len(out) == len(t) == clip.num_frames
        if ch["target"]["path"] == "rotation":
            assert np.allclose(np.linalg.norm(out, axis=1), 1, atol=1e-5)
    assert sorted(names[i] for i in animated) == sorted(H.BODY_NAMES)
    return doc, binary


def glb_world_positions(doc: dict, binary: bytes) -> dict[str, np.ndarray]:
    """(F, 3) world position of every animated body node, composing the node TRS
    chain from the animation samples (our own evaluation, y up)."""
    nodes = doc["nodes"]
    (anim,) = doc["animations"]
    tracks: dict[tuple[int, str], np.ndarray] = {}
    for ch in anim["channels"]:
        tracks[(ch["target"]["node"], ch["target"]["path"])] = accessor_array(
            doc, binary, anim["samplers"][ch["sampler"]]["output"])
    n = next(iter(tracks.values())).shape[0]
    parent = {c: i for i, nd in enumerate(nodes) for c in nd.get("children", [])}
    out: dict[str, np.ndarray] = {}
    cache: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def world(i):
        if i in cache:
            return cache[i]
        nd = nodes[i]
        t = tracks.get((i, "translation"), np.tile(nd.get("translation", [0, 0, 0]), (n, 1)))
        q = tracks.get((i, "rotation"), np.tile(nd.get("rotation", [0, 0, 0, 1]), (n, 1)))
        r = _quat_xyzw_to_mat(np.asarray(q, float))
        t = np.asarray(t, float)
        if i in parent:
            pp, pr = world(parent[i])
            p, rr = pp + np.einsum("nij,nj->ni", pr, t), pr @ r
        else:
            p, rr = t, r
        cache[i] = (p, rr)
        return cache[i]

    for i, nd in enumerate(nodes):
        if nd.get("name") in H.BODY_NAMES:
            out[nd["name"]] = world(i)[0]
    return out


def test_glb_is_valid_and_its_animation_reproduces_the_motion(tumbling):
    clip, truth = tumbling
    scene = Scene.model_validate(SCENE)
    data = export_bytes(clip, scene, "glb")
    doc, binary = check_glb(data, clip, n_objects=len(SCENE["objects"]))
    pos = glb_world_positions(doc, binary)
    for bi, name in enumerate(H.BODY_NAMES):
        err = np.linalg.norm(y_up_to_ours(pos[name]) - truth[:, bi], axis=-1)
        assert err.max() < 1e-4, (name, err.max())
    # Static objects: placed by translation + yaw about +Y, meshes in the object frame.
    by_name = {n["name"]: n for n in doc["nodes"]}
    chair = by_name["chair_1"]
    assert chair["translation"] == pytest.approx([2.3, 0.0, 0.0])
    assert chair["rotation"] == pytest.approx([0.0, 1.0, 0.0, 0.0], abs=1e-9)
    pa = doc["accessors"][doc["meshes"][chair["mesh"]]["primitives"][0]["attributes"]["POSITION"]]
    assert pa["min"][1] == pytest.approx(0.0, abs=1e-6) and 0.8 < pa["max"][1] < 1.0  # y is height
    assert "floor" in by_name


def test_glb_without_scene_has_the_character_and_a_floor():
    clip = walking_clip(20)
    doc, _ = check_glb(export_bytes(clip, None, "glb"), clip, n_objects=0)
    assert [n["name"] for n in doc["nodes"]][:15] == list(H.BODY_NAMES)


def _gltf_validator() -> tuple[str, str] | None:
    node = shutil.which("node")
    if node is None:
        return None
    for cand in (os.environ.get("GLTF_VALIDATOR_MODULE"), REPO / ".venv" / "node_modules" / "gltf-validator"):
        if cand and (Path(cand) / "package.json").is_file():
            return node, str(cand)
    r = subprocess.run([node, "-e", "console.log(require.resolve('gltf-validator'))"], capture_output=True, text=True)
    if r.returncode == 0:
        return node, str(Path(r.stdout.strip()).parent)
    return None


def test_glb_passes_the_khronos_validator(tmp_path, tumbling):
    found = _gltf_validator()
    if found is None:
        pytest.skip("gltf-validator is not installed (npm install --prefix .venv gltf-validator; needs node)")
    node, module = found
    clip, _ = tumbling
    glb = tmp_path / "clip.glb"
    glb.write_bytes(export_bytes(clip, Scene.model_validate(SCENE), "glb"))
    script = tmp_path / "validate.js"
    script.write_text(
        "const v = require(process.argv[2]); const fs = require('fs');\n"
        "v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[3])), {maxIssues: 100})\n"
        "  .then(r => console.log(JSON.stringify(r.issues)), e => { console.error(String(e)); process.exit(2); });\n")
    r = subprocess.run([node, str(script), module, str(glb)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    issues = json.loads(r.stdout)
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:10]


_THREE_SCRIPT = """
import { readFileSync } from 'fs';
import { pathToFileURL } from 'url';
const [threeDir, glbPath, ...times] = process.argv.slice(2);
const THREE = await import(pathToFileURL(threeDir + '/build/three.module.js'));
const { GLTFLoader } = await import(pathToFileURL(threeDir + '/examples/jsm/loaders/GLTFLoader.js'));
const buf = readFileSync(glbPath);
new GLTFLoader().parse(buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength), '', (gltf) => {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const clip = gltf.animations[0];
  mixer.clipAction(clip).play();
  const out = { duration: clip.duration, tracks: clip.tracks.map((t) => t.name), positions: [] };
  let last = 0;
  for (const t of times.map(Number)) {
    mixer.update(t - last);
    last = t;
    gltf.scene.updateMatrixWorld(true);
    const p = {};
    gltf.scene.traverse((o) => { if (o.name) { const v = new THREE.Vector3(); o.getWorldPosition(v); p[o.name] = [v.x, v.y, v.z]; } });
    out.positions.push(p);
  }
  console.log(JSON.stringify(out));
}, (e) => { console.error(String(e)); process.exit(2); });
"""


def test_glb_plays_in_threejs(tmp_path, tumbling):
    """three.js GLTFLoader + AnimationMixer (run in node) puts the bodies where the clip has them."""
    node = shutil.which("node")
    three = Path(os.environ.get("THREE_MODULE", REPO / ".venv" / "node_modules" / "three"))
    if node is None or not (three / "examples" / "jsm" / "loaders" / "GLTFLoader.js").is_file():
        pytest.skip("three.js is not installed (npm install --prefix .venv three; needs node)")
    clip, truth = tumbling
    glb = tmp_path / "clip.glb"
    glb.write_bytes(export_bytes(clip, Scene.model_validate(SCENE), "glb"))
    script = tmp_path / "play.mjs"
    script.write_text(_THREE_SCRIPT)
    frames = [0, 37, 75, clip.num_frames - 1]
    r = subprocess.run([node, str(script), str(three), str(glb), *[repr(f / 30.0) for f in frames]],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    out = json.loads(r.stdout)
    assert out["duration"] == pytest.approx((clip.num_frames - 1) / 30.0, abs=1e-5)
    assert len(out["tracks"]) == 16 and "pelvis.position" in out["tracks"]
    for f, pos in zip(frames, out["positions"]):
        for bi, name in enumerate(H.BODY_NAMES):
            assert np.allclose(y_up_to_ours(np.array(pos[name])), truth[f, bi], atol=1e-4), (f, name)


# ---------------------------------------------------------------------------
# MP4
# ---------------------------------------------------------------------------


def mp4_boxes(data: bytes, start: int = 0, end: int | None = None):
    end = len(data) if end is None else end
    off = start
    while off + 8 <= end:
        size, kind = struct.unpack_from(">I4s", data, off)
        head = 8
        if size == 1:
            size = struct.unpack_from(">Q", data, off + 8)[0]
            head = 16
        elif size == 0:
            size = end - off
        yield kind.decode("latin-1"), off + head, off + size
        off += size


def mp4_video_info(data: bytes) -> dict:
    """Codec, size, sample count and duration of the (only) video track, from the boxes."""
    info = {}

    def find(kind, s, e):
        for k, a, b in mp4_boxes(data, s, e):
            if k == kind:
                return a, b
        raise AssertionError(f"no {kind} box")

    moov = find("moov", 0, len(data))
    trak = find("trak", *moov)
    mdia = find("mdia", *trak)
    a, _ = find("mdhd", *mdia)
    version = data[a]
    if version == 1:
        timescale, duration = struct.unpack_from(">IQ", data, a + 20)
    else:
        timescale, duration = struct.unpack_from(">II", data, a + 12)
    info["duration_s"] = duration / timescale
    stbl = find("stbl", *find("minf", *mdia))
    a, _ = find("stsd", *stbl)
    kind = data[a + 12:a + 16].decode()
    info["codec"] = kind
    w, h = struct.unpack_from(">HH", data, a + 8 + 8 + 24)
    info["width"], info["height"] = w, h
    a, _ = find("stsz", *stbl)
    info["samples"] = struct.unpack_from(">I", data, a + 8)[0]
    info["faststart"] = [k for k, _, _ in mp4_boxes(data)].index("moov") < [k for k, _, _ in mp4_boxes(data)].index("mdat")
    return info


def decode_frame(path: Path, index: int, w: int, h: int) -> np.ndarray:
    from services.exports.video import ffmpeg_exe

    r = subprocess.run([ffmpeg_exe(), "-v", "error", "-i", str(path), "-vf", f"select=eq(n\\,{index})", "-vframes", "1",
                        "-f", "rawvideo", "-pix_fmt", "rgb24", "pipe:1"], capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr.decode()
    return np.frombuffer(r.stdout, np.uint8).reshape(h, w, 3)


@pytest.fixture(scope="module")
def has_ffmpeg():
    from services.exports.video import ffmpeg_exe

    try:
        ffmpeg_exe()
    except ExportError as exc:
        pytest.skip(str(exc))


@pytest.mark.parametrize("fps,frames", [(30, 45), (15, 23)])
def test_mp4_has_the_frames_duration_and_a_picture(tmp_path, has_ffmpeg, fps, frames):
    clip = walking_clip(45)  # 1.467 s
    data = export_bytes(clip, Scene.model_validate(SCENE), "mp4", resolution="192x108", fps=fps)
    info = mp4_video_info(data)
    assert info["codec"] == "avc1" and (info["width"], info["height"]) == (192, 108)
    assert info["samples"] == frames
    assert info["duration_s"] == pytest.approx(frames / fps, abs=1.01 / fps)
    assert info["faststart"]
    p = tmp_path / "clip.mp4"
    p.write_bytes(data)
    img = decode_frame(p, frames // 2, 192, 108)
    assert img.std() > 10  # not blank
    # The character (skin colour, redder than the grey floor) is in view, near the middle.
    skin = (img[..., 0].astype(int) - img[..., 2].astype(int)) > 25
    ys, xs = np.nonzero(skin)
    assert len(xs) > 50
    assert 0.2 < xs.mean() / 192 < 0.8 and 0.15 < ys.mean() / 108 < 0.85
    if shutil.which("ffprobe"):
        r = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                            "stream=nb_read_frames,pix_fmt,codec_name", "-of", "json", str(p)],
                           capture_output=True, text=True, timeout=60)
        st = json.loads(r.stdout)["streams"][0]
        assert st == {"codec_name": "h264", "pix_fmt": "yuv420p", "nb_read_frames": str(frames)}


def test_mp4_rejects_bad_options():
    clip = walking_clip(5)
    for res in ("641x360", "abc", "10x10", (0, 4)):
        with pytest.raises(ExportError, match="resolution"):
            export_bytes(clip, None, "mp4", resolution=res)
    with pytest.raises(ExportError, match="fps"):
        export_bytes(clip, None, "mp4", resolution="64x64", fps=0.5)
    with pytest.raises(ExportError, match="quality"):
        export_bytes(clip, None, "mp4", resolution="64x64", quality="best")


def decode_all(path: Path, w: int, h: int) -> np.ndarray:
    from services.exports.video import ffmpeg_exe

    r = subprocess.run([ffmpeg_exe(), "-v", "error", "-i", str(path), "-f", "rawvideo", "-pix_fmt", "rgb24",
                        "pipe:1"], capture_output=True, timeout=120)
    assert r.returncode == 0, r.stderr.decode()
    assert len(r.stdout) % (w * h * 3) == 0
    return np.frombuffer(r.stdout, np.uint8).reshape(-1, h, w, 3)


def test_mp4_fast_path_has_every_frame_at_the_requested_size(tmp_path, has_ffmpeg):
    """The default (quality="fast": one renderer, raw frames piped to ffmpeg): the
    requested size, one sample and one decoded frame per output time, and each
    decoded frame is the one rendered for its time. The character jumps between
    three places frame by frame, so a dropped, doubled or reordered frame puts it in
    the wrong place from there on even if the count came out right."""
    from services.exports.video import clip_to_mp4, render_clip

    n, w, h = 31, 320, 180
    q = walking_qpos(n)
    q[:, 0] = 0.7 * (np.arange(n) % 3)
    clip = clip_from_qpos(q, 30.0)
    data = clip_to_mp4(clip, None, (w, h), 30.0)
    assert data == export_bytes(clip, None, "mp4", resolution=f"{w}x{h}", fps=30)  # the default path, deterministic
    info = mp4_video_info(data)
    assert info["codec"] == "avc1" and (info["width"], info["height"]) == (w, h) and info["samples"] == n
    assert info["duration_s"] == pytest.approx(n / 30.0, abs=1.01 / 30.0)
    p = tmp_path / "fast.mp4"
    p.write_bytes(data)
    dec = decode_all(p, w, h).astype(np.int16)
    ref = np.stack(list(render_clip(clip, None, (w, h), 30.0))).astype(np.int16)
    assert len(dec) == len(ref) == n
    # Compare where the character is in some frame (the floor is the same in all).
    moving = (np.abs(ref - np.median(ref, axis=0)).max(axis=-1) > 40).any(axis=0)
    assert 0.02 < moving.mean() < 0.5
    err = np.array([np.abs(ref[:, moving] - d[moving]).mean(axis=(1, 2)) for d in dec])  # decoded x rendered
    for i in range(n):
        others = [err[i, j] for j in (i - 1, i + 1) if 0 <= j < n]
        assert err[i, i] < 0.6 * min(others), (i, err[i, max(0, i - 1):i + 2])
    # Frames rendered in one pass (one context; the path and target markers kept while
    # they stay) are the frames rendered one at a time.
    walk, scene = walking_clip(30), Scene.model_validate(SCENE)
    seq = list(render_clip(walk, scene, (w, h), 30.0))
    for i in (3, 14, 15, 29):  # the walk's path and disc, then the chair's ball
        single = next(render_clip(walk, scene, (w, h), 30.0, frames=[i]))
        assert np.abs(single.astype(np.int16) - seq[i]).mean() < 0.01, i


def test_fast_floor_is_the_infinite_floor(monkeypatch):
    """The fast renderer draws an infinite floor as a few quads (simulation.render.
    _finite_floor): the same picture as MuJoCo's 200 x 200 grid, checker in place."""
    import simulation.render as R
    from services.exports.video import render_clip

    clip = walking_clip(30)
    scene = Scene.model_validate(SCENE)
    fast = next(render_clip(clip, scene, (320, 180), 30.0, frames=[12])).astype(np.int16)
    monkeypatch.setattr(R, "_finite_floor", lambda model: None)
    grid = next(render_clip(clip, scene, (320, 180), 30.0, frames=[12])).astype(np.int16)
    assert np.abs(fast - grid).mean() < 0.3


def test_mp4_full_quality_is_the_previous_look(has_ffmpeg):
    """quality="full" keeps what the exports drew before (shadows, the model's
    multisampling and tessellation); "fast" turns those off."""
    from simulation.render import FrameRenderer

    clip = walking_clip(12)
    data = export_bytes(clip, Scene.model_validate(SCENE), "mp4", resolution="96x54", quality="full")
    info = mp4_video_info(data)
    assert (info["width"], info["height"], info["samples"]) == (96, 54, 12)
    base = H.build_model()
    for quality in ("full", "fast"):
        m = H.build_model()
        with FrameRenderer(m, 96, 54, quality=quality) as r:
            q = m.vis.quality
            if quality == "full":
                assert r.shadows and q.offsamples == base.vis.quality.offsamples > 0
                assert q.numslices == base.vis.quality.numslices and (m.geom_size == base.geom_size).all()
            else:
                assert not r.shadows and q.offsamples == 0
                assert (m.vis.global_.offwidth, m.vis.global_.offheight) == (96, 54)
            assert r.render().shape == (54, 96, 3)


def test_camera_frames_the_character_and_the_target():
    from services.exports.video import camera_track
    from simulation.scene_model import build_scene_model

    clip = walking_clip(60)
    sm = build_scene_model(Scene.model_validate(SCENE))
    tr = camera_track(clip, sm)
    # Walking: the target is the path's end; sitting: the chair's seat.
    assert np.allclose(tr["target"][0], [1.5, 0.2, 0.0])
    assert np.allclose(tr["target"][-1][:2], sm.objects["chair_1"].seat.center[:2])
    # Smooth: no jumps in the look-at or distance between frames.
    assert np.abs(np.diff(tr["lookat"], axis=0)).max() < 0.1
    assert np.abs(np.diff(tr["distance"])).max() < 0.1
    assert np.abs(np.diff(tr["azimuth"])).max() < 5.0


# ---------------------------------------------------------------------------
# write_formats, CLI
# ---------------------------------------------------------------------------


def test_write_formats_and_export_bytes(tmp_path):
    clip = walking_clip(10)
    out = write_formats(clip, SCENE, tmp_path / "out", "npz,json,bvh,glb")
    assert sorted(out) == ["bvh", "glb", "json", "npz"]
    assert load_clip(out["npz"].read_bytes()).num_frames == 10
    assert load_clip(out["json"].read_bytes()).num_frames == 10
    assert out["bvh"].read_text().startswith("HIERARCHY\nROOT pelvis")
    assert out["glb"].read_bytes()[:4] == b"glTF"
    with pytest.raises(ExportError, match="unknown format"):
        write_formats(clip, None, tmp_path, ["fbx"])
    assert set(EXPORT_FORMATS) == {"bvh", "glb", "mp4"}


def test_cli_export(tmp_path, capsys):
    from interscene.cli import main

    clip_path = tmp_path / "c.npz"
    clip_path.write_bytes(walking_clip(12).to_npz_bytes())
    scene_path = tmp_path / "scene.json"
    scene_path.write_text(json.dumps(SCENE))
    assert main(["export", str(clip_path), "--format", "bvh"]) == 0
    assert parse_bvh((tmp_path / "c.bvh").read_text())["frames"].shape[0] == 12
    assert main(["export", str(clip_path), "--format", "glb", "--scene", str(scene_path), "-o",
                 str(tmp_path / "x.glb")]) == 0
    doc, _ = read_glb((tmp_path / "x.glb").read_bytes())
    assert {"chair_1", "sofa_1", "wall"} <= {n["name"] for n in doc["nodes"]}
    (tmp_path / "d").mkdir()
    assert main(["export", str(clip_path), "--format", "json", "-o", str(tmp_path / "d")]) == 0
    assert load_clip((tmp_path / "d" / "c.json").read_bytes()).num_frames == 12
    # Bad inputs: exit 2 with a message.
    assert main(["export", str(tmp_path / "missing.npz"), "--format", "bvh"]) == 2
    bad_scene = tmp_path / "bad.json"
    bad_scene.write_text('{"objects": [{"kind": "chair"}]}')
    assert main(["export", str(clip_path), "--format", "glb", "--scene", str(bad_scene)]) == 2
    assert main(["export", str(clip_path), "--format", "mp4", "--resolution", "33x20"]) == 2
    err = capsys.readouterr().err
    assert "cannot read the clip" in err and "cannot read the scene" in err and "resolution" in err
    with pytest.raises(SystemExit):
        main(["export", str(clip_path), "--format", "fbx"])


def test_cli_export_mp4_quality(tmp_path, has_ffmpeg):
    from interscene.cli import main

    clip_path = tmp_path / "c.npz"
    clip_path.write_bytes(walking_clip(12).to_npz_bytes())
    for quality in ("fast", "full"):
        out = tmp_path / f"{quality}.mp4"
        assert main(["export", str(clip_path), "--format", "mp4", "--resolution", "64x36", "--quality", quality,
                     "-q", "-o", str(out)]) == 0
        info = mp4_video_info(out.read_bytes())
        assert (info["width"], info["height"], info["samples"]) == (64, 36, 12)
    with pytest.raises(SystemExit):
        main(["export", str(clip_path), "--format", "mp4", "--quality", "best"])


def test_synthesize_formats_writes_exports(tmp_path, monkeypatch):
    """`interscene synthesize --formats json,bvh,glb`: the job makes the clip (a stand-in
    simulation here: no trained policy needed) and, as in the worker, the exports."""
    from interscene.cli import main
    from services.schemas import JobResult
    from worker import pipeline as PL

    seen = {}

    def fake_run_job(scene, instruction, options, progress, should_cancel):
        seen["formats"] = list(options.formats)
        clip = walking_clip(15)
        return JobResult(files=PL.result_files(clip, scene, options.formats), metrics={"status": "succeeded"})

    monkeypatch.setattr(PL, "run_job", fake_run_job)
    out = tmp_path / "out"
    ex = EXAMPLES / "two_chairs"
    rc = main(["synthesize", str(ex / "scene.json"), str(ex / "instruction.json"), "-o", str(out),
               "--formats", "json,bvh,glb", "-q"])
    assert rc == 0
    assert seen["formats"] == ["json", "bvh", "glb"]
    assert sorted(p.name for p in out.iterdir()) == ["clip.bvh", "clip.glb", "clip.json", "metrics.json"]
    doc, _ = read_glb((out / "clip.glb").read_bytes())
    scene = json.loads((ex / "scene.json").read_text())
    assert {o["id"] for o in scene["objects"]} <= {n["name"] for n in doc["nodes"]}
    # Unknown formats are still refused by the job options.
    assert main(["synthesize", str(ex / "scene.json"), str(ex / "instruction.json"), "-o", str(out),
                 "--formats", "npz,fbx", "-q"]) == 2


# ---------------------------------------------------------------------------
# API: converted downloads
# ---------------------------------------------------------------------------


def _finish_job(job_id: str, files: dict[str, bytes]):
    from services.config import get_settings
    from services.queue import JobQueue
    from services.schemas import JobResult
    from services.storage import LocalStorage
    from worker.main import Worker

    q = JobQueue()
    w = Worker(queue=q, storage=LocalStorage(get_settings().storage_dir),
               run_job=lambda *a: JobResult(files=files, metrics={}), name="export-test", settings=get_settings())
    while True:
        d = q.fetch("export-test", 50)
        assert d is not None
        if d.job_id == job_id:
            return w.process(d)
        q.r.xack(q.stream, "workers", d.entry_id)


def test_api_serves_converted_clips_and_caches_them(client, has_ffmpeg):
    from services.config import get_settings
    from services.storage import LocalStorage

    req = {"scene": SCENE, "instruction": {"actions": [{"do": "sit", "object": "chair_1"}]},
           "options": {"formats": ["npz"]}}
    job_id = client.post("/v1/jobs", json=req).json()["id"]
    clip = walking_clip(20)
    assert _finish_job(job_id, {"npz": clip.to_npz_bytes()}) == "succeeded"
    # The worker stores the job's scene beside its clip; a result stored without it
    # (from before workers did) still converts, without the objects.
    stored = LocalStorage(get_settings().storage_dir)
    (scene_obj,) = [n for n in stored.list(job_id) if n.endswith("/scene.json")]
    stored.delete(job_id, scene_obj)
    r = client.get(f"/v1/jobs/{job_id}/clip?format=bvh")
    assert r.status_code == 200, r.text
    assert parse_bvh(r.text)["frames"].shape[0] == 20 and r.headers["x-export-scene"] == "absent"
    storage = LocalStorage(get_settings().storage_dir)
    names = storage.list(job_id)
    assert any(n.endswith("/clip.noscene.bvh") for n in names), names
    # Served from storage the second time (same bytes, nothing converted again).
    (name,) = [n for n in names if n.endswith("clip.noscene.bvh")]
    mtime = storage.path(job_id, name).stat().st_mtime_ns
    assert client.get(f"/v1/jobs/{job_id}/clip?format=bvh").content == r.content
    assert storage.path(job_id, name).stat().st_mtime_ns == mtime
    # With the scene stored beside the clip, GLB/MP4 include its objects.
    prefix = name.split("/")[0]
    storage.put(job_id, f"{prefix}/scene.json", json.dumps(SCENE).encode())
    r = client.get(f"/v1/jobs/{job_id}/clip?format=glb")
    assert r.status_code == 200 and r.headers["content-type"] == "model/gltf-binary"
    assert r.headers["x-export-scene"] == "included"
    doc, _ = check_glb(r.content, clip, n_objects=3)
    r = client.get(f"/v1/jobs/{job_id}/clip?format=mp4")
    assert r.status_code == 200 and r.headers["content-type"] == "video/mp4"
    assert mp4_video_info(r.content)["samples"] == 20
    # Formats outside the list are a 422; unknown jobs a 404.
    assert client.get(f"/v1/jobs/{job_id}/clip?format=fbx").status_code == 422
    assert client.get("/v1/jobs/" + "0" * 24 + "/clip?format=bvh").status_code == 404
