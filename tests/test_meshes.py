import base64
import os
import time

import numpy as np
import pytest
import trimesh

from simulation import meshes as M
from services.errors import InputError
from simulation.furniture import build_furniture, default_dims


@pytest.fixture(autouse=True)
def _dirs(mesh_dirs):
    return mesh_dirs


def b64(mesh: trimesh.Trimesh, fmt: str) -> dict:
    if fmt == "glb":  # glTF files are +y up: write what a modelling tool would
        mesh = mesh.copy()
        mesh.vertices = mesh.vertices @ M.GLTF_TO_Z_UP  # the inverse (transpose) of the loader's turn
    raw = mesh.export(file_type=fmt)
    if isinstance(raw, str):
        raw = raw.encode()
    return {"data": base64.b64encode(raw).decode(), "format": fmt}


def chair(**dims) -> trimesh.Trimesh:
    return build_furniture("chair", default_dims("chair").replace(**dims)).visual


@pytest.mark.parametrize("fmt", ["obj", "stl", "glb"])
def test_chair_round_trip_and_seat(fmt):
    f = build_furniture("chair", default_dims("chair").replace(arm_height=0.22))
    mesh = M.load_mesh(b64(f.visual, fmt))
    assert len(mesh.faces) == len(f.visual.faces)
    seat = M.find_seat(mesh)
    assert seat.height == pytest.approx(0.45, abs=0.01)
    assert np.allclose(seat.center[:2], (0, 0), atol=0.03)
    assert seat.facing_yaw_deg == pytest.approx(0.0)
    assert seat.depth == pytest.approx(0.44, abs=0.04) and seat.width == pytest.approx(0.46, abs=0.04)
    assert seat.front_offset == pytest.approx(0.22, abs=0.03)
    hulls = M.convex_hulls(mesh, cache=False)
    assert len(hulls) == len(f.parts)  # every part is already convex: no CoACD needed
    for h in hulls:
        assert h.is_convex and h.volume > 0


def test_glb_is_read_y_up():
    m = chair()
    raw = m.export(file_type="glb")  # z-up vertices written as they are: lies on its back as glTF
    loaded = M.load_mesh({"data": base64.b64encode(raw).decode(), "format": "glb"})
    assert loaded.extents[1] == pytest.approx(m.extents[2]) and loaded.extents[2] == pytest.approx(m.extents[1])
    with pytest.raises(InputError, match="y-up"):
        M.find_seat(loaded)


def test_seat_facing_follows_the_backrest():
    m = chair()
    m.apply_transform(trimesh.transformations.rotation_matrix(np.radians(90), [0, 0, 1]))
    assert M.find_seat(m).facing_yaw_deg == pytest.approx(90.0)
    m = chair()
    m.apply_transform(trimesh.transformations.rotation_matrix(np.radians(180), [0, 0, 1]))
    assert abs(M.find_seat(m).facing_yaw_deg) == pytest.approx(180.0)


def test_sofa_and_stool_seats():
    sofa = M.find_seat(build_furniture("sofa").visual)
    assert sofa.height == pytest.approx(0.42, abs=0.01) and sofa.width == pytest.approx(1.8, abs=0.05)
    assert sofa.facing_yaw_deg == 0.0
    stool = M.find_seat(build_furniture("stool").visual)
    assert stool.height == pytest.approx(0.46, abs=0.01) and np.allclose(stool.center[:2], 0, atol=0.03)


def test_scale_is_applied_before_seat_search():
    cm = chair()
    cm.apply_scale(100.0)  # authored in centimetres
    mesh = M.load_mesh(b64(cm, "stl"), scale=0.01)
    assert mesh.extents.max() < 1.0
    assert M.find_seat(mesh).height == pytest.approx(0.45, abs=0.01)
    with pytest.raises(InputError) as e:
        M.load_mesh(b64(cm, "stl"), loc=["scene", "objects", 1, "mesh"])
    assert e.value.loc == ["scene", "objects", 1, "mesh", "data"] and "m across" in e.value.msg


def test_user_seat_and_no_seat():
    bowl = trimesh.creation.icosphere(subdivisions=2, radius=0.3)
    bowl.apply_translation([0, 0, 0.3])
    with pytest.raises(InputError) as e:
        M.find_seat(trimesh.creation.torus(0.4, 0.1), ["scene", "objects", 0, "mesh"])
    assert "no seat surface found" in e.value.msg and e.value.loc == ["scene", "objects", 0, "mesh"]
    with pytest.raises(InputError):
        M.find_seat(bowl)  # a ball: nothing flat to sit on
    obj = {"id": "s", "kind": "mesh", "mesh": b64(bowl, "obj"),
           "seat": {"position": [0.0, 0.0, 0.6], "facing_yaw_deg": 45.0}}
    asset = M.load_mesh_object(obj, ["scene", "objects", 2])
    s = asset.seat()
    assert s.center == (0.0, 0.0, 0.6) and s.facing_yaw_deg == 45.0
    obj["seat"] = {"position": [3.0, 0.0, 0.6], "facing_yaw_deg": 0.0}
    with pytest.raises(InputError) as e:
        M.load_mesh_object(obj, ["scene", "objects", 2]).seat()
    assert e.value.loc == ["scene", "objects", 2, "seat", "position"]


def test_paths_under_the_root_only(_dirs, tmp_path):
    root = _dirs
    (root / "sub").mkdir()
    chair().export(root / "sub" / "chair.obj")
    (tmp_path / "secret.obj").write_text("v 0 0 0\n")
    mesh = M.load_mesh({"path": "sub/chair.obj"})
    assert len(mesh.faces) > 0
    loc = ["scene", "objects", 4, "mesh"]
    for bad in ["../secret.obj", "sub/../../secret.obj", str(tmp_path / "secret.obj"), "/etc/passwd",
                "C:/x.obj", "sub/..\\..\\secret.obj", "a\x00b.obj", "~/x.obj"]:
        with pytest.raises(InputError) as e:
            M.load_mesh({"path": bad}, loc=loc)
        assert e.value.loc == loc + ["path"], bad
    os.symlink(tmp_path / "secret.obj", root / "link.obj")
    with pytest.raises(InputError, match="outside"):
        M.load_mesh({"path": "link.obj"}, loc=loc)
    with pytest.raises(InputError, match="no mesh file"):
        M.load_mesh({"path": "sub/missing.obj"}, loc=loc)
    (root / "notes.txt").write_text("hello")
    with pytest.raises(InputError, match="unsupported"):
        M.load_mesh({"path": "notes.txt"}, loc=loc)


def test_limits_before_heavy_work(monkeypatch):
    loc = ["scene", "objects", 0, "mesh"]
    monkeypatch.setenv("INTERSCENE_MESH_MAX_FACES", "50")  # the chair has 72 faces
    for fmt in ("stl", "obj", "glb"):
        with pytest.raises(InputError, match="72 faces; the limit is 50") as e:
            M.load_mesh(b64(chair(), fmt), loc=loc)
        assert e.value.loc == loc + ["data"]
    monkeypatch.setenv("INTERSCENE_MESH_MAX_FACES", "200000")
    monkeypatch.setenv("INTERSCENE_MESH_MAX_BYTES", "1000")
    with pytest.raises(InputError, match="limit"):
        M.load_mesh(b64(chair(), "stl"), loc=loc)
    big = "A" * 10_000_000  # rejected by length, without decoding
    t0 = time.perf_counter()
    with pytest.raises(InputError, match="encoded mesh"):
        M.load_mesh({"data": big, "format": "stl"}, loc=loc)
    assert time.perf_counter() - t0 < 0.5


@pytest.mark.parametrize("text,match", [
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n", "flat"),
    ("v 0 0 0\nv 1 0 0\nv 0 nan 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n", "NaN"),
    ("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n", "no faces|degenerate|flat"),
])
def test_degenerate_meshes(text, match):
    loc = ["scene", "objects", 5, "mesh"]
    with pytest.raises(InputError, match=match) as e:
        M.load_mesh({"data": base64.b64encode(text.encode()).decode(), "format": "obj"}, loc=loc)
    assert e.value.loc == loc + ["data"]


def test_bad_sources():
    loc = ["m"]
    with pytest.raises(InputError, match="base64") as e:
        M.load_mesh({"data": "not base64!!", "format": "stl"}, loc=loc)
    assert e.value.loc == ["m", "data"]
    with pytest.raises(InputError) as e:
        M.load_mesh({"data": "AAAA", "format": "ply"}, loc=loc)
    assert e.value.loc == ["m", "format"]
    with pytest.raises(InputError, match="could not read|no faces|no triangle") as e:
        M.load_mesh({"data": base64.b64encode(b"glTF garbage" * 10).decode(), "format": "glb"}, loc=loc)
    assert e.value.loc == ["m", "data"]
    with pytest.raises(InputError):
        M.load_mesh({"path": "x.obj", "data": "AAAA", "format": "obj"}, loc=loc)
    with pytest.raises(InputError) as e:
        M.load_mesh(b64(chair(), "stl"), scale=[1, -1, 1], loc=["o", "mesh"], scale_loc=["o", "scale"])
    assert e.value.loc == ["o", "scale"]


def test_convex_mesh_is_its_own_hull(monkeypatch):
    box = trimesh.creation.box([0.5, 0.4, 0.7])
    monkeypatch.setattr(M, "_run_coacd", lambda *a, **k: pytest.fail("CoACD called for a convex mesh"))
    hulls = M.convex_hulls(M.load_mesh(b64(box, "stl")), cache=False)
    assert len(hulls) == 1 and hulls[0].volume == pytest.approx(0.14, rel=1e-6)


def test_torus_decomposition_is_cached(tmp_path, monkeypatch):
    torus = M.load_mesh(b64(trimesh.creation.torus(0.4, 0.1, major_sections=24, minor_sections=12), "stl"))
    t0 = time.perf_counter()
    hulls = M.convex_hulls(torus)
    first = time.perf_counter() - t0
    assert 3 <= len(hulls) <= M.COACD_PARAMS["max_convex_hull"]
    assert all(h.is_convex for h in hulls)
    # the hulls cover the torus: every vertex lies in some hull (within a little)
    inside = np.zeros(len(torus.vertices), bool)
    for h in hulls:
        inside |= h.nearest.signed_distance(torus.vertices) > -0.02
    assert inside.all()
    # the hole stays open: the centre is in no hull
    assert not any(h.contains([[0.0, 0.0, 0.0]])[0] for h in hulls)
    assert list((tmp_path / "cache" / "hulls").glob("*.npz"))
    monkeypatch.setattr(M, "_run_coacd", lambda *a, **k: pytest.fail("decomposed twice"))
    again = M.convex_hulls(torus)
    assert len(again) == len(hulls)
    assert np.allclose(np.concatenate([h.vertices for h in again]), np.concatenate([h.vertices for h in hulls]))
    assert first < 30


def test_load_mesh_object_shares_one_load():
    obj = {"id": "c", "kind": "mesh", "mesh": b64(chair(), "glb"), "pose": {"position": [0, 0, 0]}}
    a = M.load_mesh_object(obj, ["scene", "objects", 0])
    b = M.load_mesh_object(dict(obj), ["scene", "objects", 1])
    assert a.mesh is b.mesh
    assert a.hulls() is b.hulls()
    assert a.seat().height == pytest.approx(0.45, abs=0.01)


def test_single_piece_chair_decomposes_in_seconds():
    f = build_furniture("chair", default_dims("chair").replace(arm_height=0.2))
    merged = trimesh.boolean.union([p.mesh() for p in f.parts], engine="manifold")
    assert len(merged.split(only_watertight=False)) == 1 and not merged.is_convex
    mesh = M.load_mesh(b64(merged, "obj"))
    t0 = time.perf_counter()
    hulls = M.convex_hulls(mesh, cache=False)
    assert time.perf_counter() - t0 < 20
    assert 4 <= len(hulls) <= M.COACD_PARAMS["max_convex_hull"]
    total = sum(h.volume for h in hulls)
    assert mesh.volume * 0.9 < total < mesh.volume * 2.0
    seat = M.find_seat(mesh)
    assert seat.height == pytest.approx(0.45, abs=0.01) and seat.facing_yaw_deg == 0.0


def test_hulls_decomposed_on_one_host_are_reused_on_another(tmp_path, monkeypatch):
    """Two workers with their own disk caches and one result store: the second never
    decomposes the mesh (the hulls come from the store's shared area), and result
    sweeps, which walk job folders, do not see that area."""
    from services.storage import LocalStorage

    store = LocalStorage(tmp_path / "results")
    torus = M.load_mesh(b64(trimesh.creation.torus(0.4, 0.1, major_sections=24, minor_sections=12), "stl"))
    M.use_shared_hull_store(store)
    try:
        first = M.convex_hulls(torus, cache=tmp_path / "host_a")
        assert list((tmp_path / "results" / "_shared" / "hulls").glob("*.npz"))
        monkeypatch.setattr(M, "_run_coacd", lambda *a, **k: pytest.fail("decomposed again on host b"))
        second = M.convex_hulls(torus, cache=tmp_path / "host_b")
    finally:
        M.use_shared_hull_store(None)
    assert len(second) == len(first) >= 3
    assert np.allclose(np.concatenate([h.vertices for h in second]), np.concatenate([h.vertices for h in first]))
    assert list((tmp_path / "host_b" / "hulls").glob("*.npz"))  # and now on host b's disk too
    assert list(store.iter_jobs()) == []


def test_a_worker_shares_hulls_through_its_result_store(tmp_path):
    from services.storage import LocalStorage
    from worker.main import Worker

    store = LocalStorage(tmp_path / "results")
    try:
        Worker(queue=object(), storage=store, run_job=lambda *a, **k: None, name="w")
        assert M._shared_hull_store is store
    finally:
        M.use_shared_hull_store(None)
