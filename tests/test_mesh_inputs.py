"""Furniture meshes as DCC tools export them: textured OBJ and GLB, origins off the
floor, y-up files, mm / cm / dm units, tables, garbage. Every problem is a 422 at
submit naming the field; what was detected is reported by validation and by the
job. The meshes are built here from trimesh boxes (a chair: seat slab, four legs,
a back; a table: top and four legs)."""
from __future__ import annotations

import asyncio
import base64
import json
import os
import threading
import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from simulation import furniture as F
from simulation import meshes as M
from simulation import upholstered as U
from simulation.clip import Clip

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from api.app import create_app

REPO = Path(__file__).resolve().parents[1]
MODELS = Path(os.environ.get("INTERSCENE_MODELS_DIR", REPO / "models"))

SEAT_H, SEAT_W, SEAT_D, BACK = 0.45, 0.46, 0.44, 0.42  # the chair below
CHAIR_PARTS = 6  # seat, four legs, back: each a convex box, so one hull each


# ---------------------------------------------------------------------------
# Meshes
# ---------------------------------------------------------------------------


def slab(lo, hi) -> trimesh.Trimesh:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return trimesh.creation.box(hi - lo, trimesh.transformations.translation_matrix((lo + hi) / 2))


def chair(seat_h: float = SEAT_H, t: float = 0.04, leg: float = 0.04) -> trimesh.Trimesh:
    """Origin on the floor under the seat centre, facing +x, back behind at -x."""
    d, w = SEAT_D, SEAT_W
    parts = [slab((-d / 2, -w / 2, seat_h - t), (d / 2, w / 2, seat_h))]
    for sx in (-1, 1):
        for sy in (-1, 1):
            x, y = sx * (d / 2 - leg / 2), sy * (w / 2 - leg / 2)
            parts.append(slab((x - leg / 2, y - leg / 2, 0.0), (x + leg / 2, y + leg / 2, seat_h - t)))
    parts.append(slab((-d / 2 - 0.04, -w / 2, seat_h - t), (-d / 2, w / 2, seat_h + BACK)))
    return trimesh.util.concatenate(parts)


def table(top_h: float, length: float, depth: float, t: float = 0.04, leg: float = 0.05) -> trimesh.Trimesh:
    """Top `length` along x, `depth` along y, on four legs; origin on the floor."""
    parts = [slab((-length / 2, -depth / 2, top_h - t), (length / 2, depth / 2, top_h))]
    for sx in (-1, 1):
        for sy in (-1, 1):
            x, y = sx * (length / 2 - leg), sy * (depth / 2 - leg)
            parts.append(slab((x - leg / 2, y - leg / 2, 0.0), (x + leg / 2, y + leg / 2, top_h - t)))
    return trimesh.util.concatenate(parts)


def centred(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The mesh with its origin at its bounding-box centre (vertices from -h/2), as
    many DCC exports have it."""
    m = mesh.copy()
    m.apply_translation(-m.bounds.mean(axis=0))
    return m


def y_up(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The same object drawn y-up (the inverse of the loader's turn)."""
    m = mesh.copy()
    m.vertices = m.vertices @ M.Y_UP_TO_Z_UP  # orthogonal: the transpose is the inverse
    return m


def textured(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    m = mesh.copy()
    uv = (m.vertices[:, :2] - m.vertices[:, :2].min(axis=0)) / np.ptp(m.vertices[:, :2], axis=0)
    m.visual = trimesh.visual.TextureVisuals(uv=uv, image=Image.new("RGB", (16, 16), (150, 90, 40)))
    return m


def file_bytes(mesh: trimesh.Trimesh, fmt: str) -> bytes:
    if fmt == "obj" and isinstance(mesh.visual, trimesh.visual.TextureVisuals):
        text, files = trimesh.exchange.obj.export_obj(mesh, include_texture=True, return_texture=True)
        assert set(files) == {"material.mtl", "material_0.png"}  # not sent: an embedded OBJ has no neighbours
        return text.encode()
    raw = mesh.export(file_type=fmt)
    return raw.encode() if isinstance(raw, str) else raw


def source(mesh: trimesh.Trimesh, fmt: str) -> dict:
    return {"data": base64.b64encode(file_bytes(mesh, fmt)).decode(), "format": fmt}


def mesh_object(src: dict, position=(2.5, 0.0, 0.0), yaw=180.0, oid="m", **fields) -> dict:
    return {"id": oid, "kind": "mesh", "pose": {"position": list(position), "yaw_deg": yaw}, "mesh": src, **fields}


def scene_of(*objects, start=(0.0, 0.0)) -> dict:
    return {"version": 1, "objects": list(objects), "character": {"position": list(start), "yaw_deg": 0.0}}


def sit_on(oid: str = "m") -> dict:
    return {"actions": [{"do": "sit", "object": oid}]}


IDLE = {"actions": [{"do": "idle", "seconds": 1.0}]}


@pytest.fixture(autouse=True)
def _mesh_dirs(mesh_dirs):
    return mesh_dirs
    return root


@pytest.fixture
def client(service_env):
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        yield c


def detail(r) -> list[dict]:
    assert r.status_code == 422, r.text
    return r.json()["detail"]


# ---------------------------------------------------------------------------
# Formats
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["obj", "glb"])
def test_textured_files_load_and_their_seat_is_found(fmt):
    m = textured(chair())
    raw = file_bytes(y_up(m) if fmt == "glb" else m, fmt)
    if fmt == "obj":
        assert b"mtllib material.mtl" in raw and b"usemtl" in raw and b"\nvt " in raw
    else:  # the texture image travels inside the GLB
        doc = json.loads(raw[20:20 + int.from_bytes(raw[12:16], "little")])
        assert doc["images"] and doc["materials"] and doc["textures"]
    obj = mesh_object({"data": base64.b64encode(raw).decode(), "format": fmt}, position=(0, 0, 0), yaw=0)
    asset = M.load_mesh_object(obj, ["scene", "objects", 0])
    assert asset.mesh.extents[2] == pytest.approx(SEAT_H + BACK)
    seat = asset.seat()
    assert seat.height == pytest.approx(SEAT_H, abs=0.01) and seat.facing_yaw_deg == 0.0


def test_a_file_whose_mtl_and_texture_are_missing_loads(_mesh_dirs):
    text = file_bytes(textured(chair()), "obj")  # mtllib / usemtl name files that are not there
    (_mesh_dirs / "chair.obj").write_bytes(text)
    asset = M.load_mesh_object({"id": "c", "kind": "mesh", "mesh": {"path": "chair.obj"},
                                "pose": {"position": [0, 0, 0]}}, ["scene", "objects", 0])
    assert asset.seat().height == pytest.approx(SEAT_H, abs=0.01)


# ---------------------------------------------------------------------------
# A real job: a centred, textured OBJ lifted by pose z is sat on
# ---------------------------------------------------------------------------


def test_centred_textured_obj_lifted_by_pose_z_is_sat_on(tmp_path, monkeypatch):
    """The sit policy in models/ sits on it; metrics.json and the clip header report
    the seat found in the world and the hull count."""
    if not (MODELS / "sit.onnx").is_file():
        pytest.skip(f"{MODELS}/sit.onnx is not there")
    from worker.pipeline import synthesize_cli
    from worker.scheduler import ScenePathPlanner
    from services.schemas import Scene

    mesh = centred(textured(chair()))
    half = float(mesh.extents[2]) / 2
    assert mesh.bounds[0][2] == pytest.approx(-half)
    obj = mesh_object(source(mesh, "obj"), position=(2.5, 0.0, half), yaw=180.0, oid="chair_mesh")
    # start on the chair's standing spot: the sit alone, no walk
    start = ScenePathPlanner(Scene.model_validate(scene_of(obj))).to_object((0.0, 0.0), "chair_mesh").goal
    (tmp_path / "scene.json").write_text(json.dumps(scene_of(obj, start=tuple(float(v) for v in start))))
    (tmp_path / "instruction.json").write_text(json.dumps(sit_on("chair_mesh")))
    monkeypatch.setenv("INTERSCENE_MODELS_DIR", str(MODELS))
    out = tmp_path / "out"
    code = synthesize_cli(str(tmp_path / "scene.json"), str(tmp_path / "instruction.json"), str(out),
                          progress=False)
    metrics = json.loads((out / "metrics.json").read_text())
    assert code == 0 and metrics["status"] == "succeeded", metrics.get("failure")
    assert metrics["steps"][0]["kind"] == "sit" and metrics["steps"][0]["status"] == "done"
    (report,) = metrics["meshes"]
    assert report["id"] == "chair_mesh" and report["index"] == 0 and report["seat_error"] is None
    seat = report["seat"]
    assert seat["height_m"] == pytest.approx(SEAT_H, abs=0.01)  # above the floor, not above the origin
    assert seat["position"][:2] == pytest.approx([2.5, 0.0], abs=0.03)
    assert seat["position"][2] == pytest.approx(SEAT_H, abs=0.01)
    assert abs(seat["facing_yaw_deg"]) == pytest.approx(180.0)  # away from the back, turned with the pose
    assert seat["width_m"] == pytest.approx(SEAT_W, abs=0.04) and seat["source"] == "detected"
    assert report["hulls"] == CHAIR_PARTS
    clip = Clip.from_npz_bytes((out / "clip.npz").read_bytes())
    assert clip.meta["meshes"] == metrics["meshes"]
    # the pelvis ends seated on this seat (its target is 5 cm above the seat top)
    pelvis = clip.root_pos[-1]
    assert np.linalg.norm(pelvis[:2] - np.array(seat["position"][:2])) < 0.15
    assert abs(pelvis[2] - (SEAT_H + F.SIT_TARGET_OFFSET)) < 0.1


# ---------------------------------------------------------------------------
# Submit-time validation (POST /v1/jobs, /v1/batches, /v1/scenes/validate)
# ---------------------------------------------------------------------------


def submit(client, obj: dict, instruction: dict | None = None):
    return client.post("/v1/jobs", json={"scene": scene_of(obj), "instruction": instruction or sit_on(obj["id"])})


def validate(client, obj: dict, instruction: dict | None = None):
    return client.post("/v1/scenes/validate",
                       json={"scene": scene_of(obj), "instruction": instruction or sit_on(obj["id"])})


def test_y_up_files_say_so_with_up_axis(client):
    for fmt in ("obj", "stl"):
        src = source(y_up(chair()), fmt)
        r = validate(client, mesh_object(src, up_axis="y"))
        assert r.status_code == 200, r.text
        (report,) = r.json()["meshes"]
        assert report["seat"]["height_m"] == pytest.approx(SEAT_H, abs=0.01)
        assert abs(report["seat"]["facing_yaw_deg"]) == pytest.approx(180.0)
        assert submit(client, mesh_object(src, up_axis="y")).status_code == 202
        # read z-up, the chair lies on its back: its back reaches 0.26 m below the floor
        (err,) = detail(submit(client, mesh_object(src)))
        assert err["loc"] == ["scene", "objects", 0, "pose", "position"] and "below the floor" in err["msg"]
    (err,) = detail(submit(client, mesh_object(source(y_up(chair()), "glb"), up_axis="z")))
    assert err["loc"] == ["scene", "objects", 0, "up_axis"] and "glTF" in err["msg"]
    (err,) = detail(submit(client, mesh_object(source(chair(), "obj"), up_axis="x")))
    assert err["loc"] == ["scene", "objects", 0, "up_axis"]


@pytest.mark.parametrize("unit,factor", [("millimetres", 0.001), ("centimetres", 0.01), ("decimetres", 0.1)])
def test_mm_cm_and_dm_meshes_are_refused_naming_the_unit(client, unit, factor):
    big = chair()
    big.apply_scale(1.0 / factor)
    (err,) = detail(submit(client, mesh_object(source(big, "stl")), IDLE))
    assert err["loc"] == ["scene", "objects", 0, "mesh", "data"]
    assert f"likely {unit}; set scale {factor:g}" in err["msg"]
    assert f"{(SEAT_H + BACK) / factor:.4g} units tall" in err["msg"]
    # the scale it suggests makes it pass, and sit-able
    assert submit(client, mesh_object(source(big, "stl"), scale=factor)).status_code == 202


def test_metres_keep_passing_whatever_the_furniture():
    for height in (0.3, 0.45, 0.87, 1.2, 2.4, 3.5):  # a footstool to a wardrobe
        M._check_units(np.array([0.5, 0.5, height]), np.ones(3), ["m"])
    # the unit that brings the height nearest a chair's 0.4-1.2 m
    for height, unit in ((450, "millimetres"), (1200, "millimetres"), (2400, "millimetres"), (45, "centimetres"),
                         (120, "centimetres"), (4.5, "decimetres"), (12, "decimetres"), (3.6, "decimetres")):
        assert M.likely_unit(height)[0] == unit, height


def test_below_the_floor_is_refused_by_how_much_unless_grounded(client):
    mesh = centred(chair())
    half = float(mesh.extents[2]) / 2
    src = source(mesh, "obj")
    (err,) = detail(submit(client, mesh_object(src, position=(2.5, 0.0, 0.0)), IDLE))
    assert err["loc"] == ["scene", "objects", 0, "pose", "position"]
    assert f"reaches {half:.3f} m below the floor" in err["msg"] and '"ground": true' in err["msg"]
    # within the 1 cm tolerance
    assert submit(client, mesh_object(src, position=(2.5, 0.0, half - 0.005))).status_code == 202
    # ground: true drops it onto the floor, from below or above
    for z in (0.0, 1.0):
        r = validate(client, mesh_object(src, position=(2.5, 0.0, z), ground=True))
        assert r.status_code == 200, r.text
        assert r.json()["meshes"][0]["seat"]["height_m"] == pytest.approx(SEAT_H, abs=0.01)
    # lifted too far (no ground), the seat is outside the heights trained on
    (err,) = detail(submit(client, mesh_object(src, position=(2.5, 0.0, half + 0.3))))
    assert err["loc"] == ["scene", "objects", 0, "mesh"] and "0.75 m above the floor" in err["msg"]


@pytest.mark.parametrize("fmt", ["obj", "stl", "glb"])
def test_garbage_bytes_are_a_422_at_submit_even_when_not_sat_on(client, fmt):
    src = {"data": base64.b64encode(np.random.default_rng(1).bytes(4096)).decode(), "format": fmt}
    for r in (submit(client, mesh_object(src), IDLE), validate(client, mesh_object(src), IDLE)):
        (err,) = detail(r)
        assert err["loc"] == ["scene", "objects", 0, "mesh", "data"] and err["type"] == "mesh", err


def test_a_mesh_without_a_seat_is_a_422_when_sat_on_only(client):
    ball = trimesh.creation.icosphere(subdivisions=2, radius=0.3)
    ball.apply_translation([0, 0, 0.3])
    obj = mesh_object(source(ball, "stl"))
    (err,) = detail(submit(client, obj))
    assert err["loc"] == ["scene", "objects", 0, "mesh"] and "no seat surface found" in err["msg"]
    assert submit(client, obj, IDLE).status_code == 202  # an obstacle needs no seat
    r = validate(client, obj, IDLE)
    assert r.status_code == 200 and r.json()["meshes"][0]["seat"] is None
    assert "no seat surface found" in r.json()["meshes"][0]["seat_error"]


def test_tables_are_not_seats(client):
    dining = mesh_object(source(table(0.74, 1.6, 0.9), "stl"), oid="dining")
    coffee = mesh_object(source(table(0.40, 1.2, 0.6), "obj"), oid="coffee")  # facing +x: along its long axis
    for obj in (dining, coffee):
        for r in (submit(client, obj), validate(client, obj)):
            (err,) = detail(r)
            assert err["loc"] == ["scene", "objects", 0, "mesh"] and err["msg"].startswith("looks like a table"), err
    (err,) = detail(client.post("/v1/batches", json={"scene": scene_of(dining), "instruction": sit_on("dining"),
                                                     "seeds": [0, 1]}))
    assert err["loc"] == ["scene", "objects", 0, "mesh"] and "table" in err["msg"]
    # the user may still say where to sit on the coffee table (its height was trained on)
    r = validate(client, {**coffee, "seat": {"position": [0.0, 0.0, 0.40], "facing_yaw_deg": 0.0}})
    assert r.status_code == 200 and r.json()["meshes"][0]["seat"]["source"] == "given"
    # not on the dining table: 0.74 m is above the trained heights
    (err,) = detail(validate(client, {**dining, "seat": {"position": [0.0, 0.0, 0.74]}}))
    assert err["loc"] == ["scene", "objects", 0, "seat", "position"] and "0.30-0.60 m" in err["msg"]


def test_seat_heights_are_the_trained_ones_and_the_low_upholstered_ones(client):
    """Accepted: the procedural training range, and below it down to the lowest
    upholstered seats the policies were measured on (a 0.32 m chair passes)."""
    trained_lo, trained_hi = F.TRAINED_SEAT_HEIGHTS
    assert (trained_lo, trained_hi) == (min(r["seat_height"][0] for r in F.RANGES.values()),
                                        max(r["seat_height"][1] for r in F.RANGES.values()))
    lo, hi = F.SUPPORTED_SEAT_HEIGHTS
    assert lo < trained_lo and hi == trained_hi
    assert lo <= min(U.random_params("club_armchair", k)["seat_height"] for k in range(200))
    for h, ok in ((lo, True), (0.32, True), (hi, True), (hi + 0.05, False)):
        r = validate(client, mesh_object(source(chair(seat_h=h), "stl")))
        if ok:
            assert r.status_code == 200, (h, r.text)
        else:
            (err,) = detail(r)
            assert f"{lo:.2f}-{hi:.2f} m high" in err["msg"] and err["loc"] == ["scene", "objects", 0, "mesh"]
    # lower than that, the seat search itself starts at the lowest accepted height
    assert M.SEAT_BAND[0] >= lo - M.SEAT_HEIGHT_TOL
    low = chair(seat_h=lo - 0.03)
    r = validate(client, mesh_object(source(low, "stl")), IDLE)
    assert r.status_code == 200 and "no seat surface found" in r.json()["meshes"][0]["seat_error"]
    (err,) = detail(validate(client, mesh_object(source(low, "stl"), seat={"position": [0.0, 0.0, lo - 0.03]})))
    assert f"{lo:.2f}-{hi:.2f} m high" in err["msg"] and err["loc"] == ["scene", "objects", 0, "seat", "position"]


def test_a_chair_at_a_table_sits_on_the_chair():
    set_ = trimesh.util.concatenate([table(0.74, 1.2, 0.8), chair().apply_translation([0.0, -0.9, 0.0])])
    seat = M.load_mesh_object(mesh_object(source(set_, "stl"), position=(0, 0, 0), yaw=0),
                              ["scene", "objects", 0]).seat()
    assert seat.center[:2] == pytest.approx((0.0, -0.9), abs=0.03) and seat.height == pytest.approx(SEAT_H, abs=0.01)


def test_validate_reports_the_seat_and_the_hull_count_once_known(client):
    obj = mesh_object(source(chair(), "stl"), position=(1.0, 2.0, 0.0), yaw=90.0)
    r = validate(client, obj)
    assert r.status_code == 200, r.text
    (report,) = r.json()["meshes"]
    assert report["id"] == "m" and report["hulls"] is None  # not decomposed yet
    seat = report["seat"]
    assert seat["position"] == pytest.approx([1.0, 2.0, SEAT_H], abs=0.03)
    assert seat["facing_yaw_deg"] == pytest.approx(90.0) and seat["depth_m"] == pytest.approx(SEAT_D, abs=0.04)
    M.load_mesh_object(obj, ["scene", "objects", 0]).hulls()  # what a worker does on first use
    M._LOADED.clear()  # another process: only the disk cache knows
    assert validate(client, obj).json()["meshes"][0]["hulls"] == CHAIR_PARTS


def dense_chair(faces: int = 50_000) -> trimesh.Trimesh:
    """The chair with about `faces` triangles: finely split slabs, many-sided round legs."""
    d, w, t = SEAT_D, SEAT_W, 0.04
    parts = []
    for s in (slab((-d / 2, -w / 2, SEAT_H - t), (d / 2, w / 2, SEAT_H)),
              slab((-d / 2 - 0.04, -w / 2, SEAT_H - t), (-d / 2, w / 2, SEAT_H + BACK))):
        parts.append(trimesh.Trimesh(*trimesh.remesh.subdivide_to_size(s.vertices, s.faces, max_edge=0.0195)))
    sections = (faces - sum(len(p.faces) for p in parts)) // 16  # a cylinder has 4 * sections faces
    for sx in (-1, 1):
        for sy in (-1, 1):
            leg = trimesh.creation.cylinder(radius=0.02, height=SEAT_H - t, sections=sections)
            parts.append(leg.apply_translation([sx * (d / 2 - 0.03), sy * (w / 2 - 0.03), (SEAT_H - t) / 2]))
    return trimesh.util.concatenate(parts)


def test_a_50k_face_chair_is_checked_within_the_budget():
    """README "Furniture meshes" gives 0.5-1.3 s for parse + seat search of a 50k-face
    chair; this holds it to well under 5 s on a loaded machine."""
    import time

    from services.schemas import Instruction, Scene

    mesh = dense_chair()
    assert len(mesh.faces) == 50_000
    scene = Scene.model_validate(scene_of(mesh_object(source(mesh, "stl"))))
    t0 = time.perf_counter()
    reports, problems = M.inspect_scene_meshes(scene, [Instruction.model_validate(sit_on())])
    took = time.perf_counter() - t0
    assert problems == [] and reports[0]["seat"]["height_m"] == pytest.approx(SEAT_H, abs=0.01)
    assert took < 5.0, took


def test_mesh_checks_run_off_the_event_loop(monkeypatch):
    """The geometry work runs in a worker thread, never on the event loop (where it
    would stall every other request for its duration)."""
    from api import service

    threads = []
    real = M.inspect_scene_meshes

    def spy(*a, **k):
        try:
            asyncio.get_running_loop()
            threads.append("event loop")
        except RuntimeError:
            threads.append(threading.current_thread().name)
        return real(*a, **k)

    monkeypatch.setattr(M, "inspect_scene_meshes", spy)
    body = json.dumps({"scene": scene_of(mesh_object(source(chair(), "stl"))), "instruction": sit_on()}).encode()
    assert len(body) < service.OFFLOAD_BYTES  # small: the body parse itself stays on the loop
    out = asyncio.run(service.validate_scene_body(body))
    assert out["meshes"][0]["seat"]["height_m"] == pytest.approx(SEAT_H, abs=0.01)
    assert threads and "event loop" not in threads and threads[0] != threading.main_thread().name


def test_seat_searches_are_memoised_by_content_and_placement(monkeypatch):
    searches = []
    real = M.find_seat_layout
    monkeypatch.setattr(M, "find_seat_layout", lambda *a, **k: searches.append(k.get("floor_z")) or real(*a, **k))
    obj = mesh_object(source(chair(), "stl"))
    first = M.load_mesh_object(obj, ["scene", "objects", 0]).seat()
    assert M.load_mesh_object(obj, ["scene", "objects", 3]).seat() == first and searches == [0.0]
    lifted = M.load_mesh_object({**obj, "pose": {"position": [2.5, 0.0, 0.1]}}, ["scene", "objects", 0])
    assert lifted.seat().height - lifted.floor_z == pytest.approx(SEAT_H + 0.1, abs=0.01)
    assert searches == [0.0, -0.1]  # another placement is another search
