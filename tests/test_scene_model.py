"""Scene -> MuJoCo model: geoms per object, names, friction/condim, seats and
bounding boxes in the world frame, contact attribution and the cache."""
from __future__ import annotations

import base64
import math

import mujoco
import numpy as np
import pytest

from simulation import furniture as F
from simulation import humanoid as H
from simulation import scene_model as SM
from services.errors import InputError
from services.schemas import Scene


@pytest.fixture(autouse=True)
def _mesh_dirs(tmp_path, monkeypatch):
    monkeypatch.setenv("INTERSCENE_MESH_ROOT", str(tmp_path))
    monkeypatch.setenv("INTERSCENE_CACHE_DIR", str(tmp_path / "cache"))


def scene(*objects, start=(0.0, 0.0)) -> Scene:
    return Scene.model_validate({"character": {"position": list(start)}, "objects": list(objects)})


def chair(id="chair_1", pos=(2.0, 1.0, 0.0), yaw=90.0, **dims):
    o = {"id": id, "kind": "chair", "pose": {"position": list(pos), "yaw_deg": yaw}}
    if dims:
        o["dims"] = dims
    return o


def geom_names(model) -> list[str]:
    return [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(model.ngeom)]


def test_geoms_names_and_contact_parameters():
    s = scene(chair(arm_height=0.2), {"id": "sofa", "kind": "sofa", "pose": {"position": [-2, 0, 0]}},
              {"id": "stool", "kind": "stool", "pose": {"position": [0, 3, 0]}},
              {"id": "crate.2", "kind": "box", "size": [1.0, 0.5, 0.7], "pose": {"position": [3, -2, 0], "yaw_deg": 30}})
    sm = SM.build_scene_model(s, use_cache=False)
    m = sm.model
    names = geom_names(m)
    counts = {"chair_1": len(F.build_furniture("chair", F.default_dims("chair").replace(arm_height=0.2)).parts),
              "sofa": len(F.build_furniture("sofa").parts), "stool": len(F.build_furniture("stool").parts),
              "crate.2": 1}
    n_char = sum(len(b.geoms) for b in H.BODIES)
    assert m.ngeom == 1 + sum(counts.values()) + n_char
    assert m.nbody == 1 + H.NUM_BODIES  # objects add no bodies: body ids stay humanoid index + 1
    for oid, n in counts.items():
        info = sm.objects[oid]
        assert len(info.geom_ids) == n
        for g in info.geom_ids:
            assert names[g].startswith(f"obj:{oid}:")
            assert m.geom_bodyid[g] == 0 and sm.geom_object[g] == info.index
            assert m.geom_condim[g] == 3 and m.geom_friction[g][0] == pytest.approx(1.0)
    assert "obj:crate.2:box" in names and "obj:chair_1:seat" in names and "obj:chair_1:arm_l" in names
    assert sm.geom_object[sm.floor_geom] == -1 and names[sm.floor_geom] == "floor"
    assert (sm.geom_object[m.geom_bodyid > 0] == -2).all()
    # box geom: full extents from the schema, resting on the floor, rotated by its yaw
    g = sm.objects["crate.2"].geom_ids[0]
    np.testing.assert_allclose(m.geom_size[g], [0.5, 0.25, 0.35])
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    np.testing.assert_allclose(d.geom_xpos[g], [3, -2, 0.35], atol=1e-9)
    yaw = math.atan2(d.geom_xmat[g][3], d.geom_xmat[g][0])
    assert math.degrees(yaw) == pytest.approx(30.0)


def test_rotated_chair_seat_and_bbox_in_world():
    dims = dict(seat_height=0.5, seat_depth=0.48, seat_width=0.5)
    s = scene(chair(pos=(2.0, 1.0, 0.0), yaw=90.0, **dims))
    sm = SM.build_scene_model(s, use_cache=False)
    info = sm.objects["chair_1"]
    seat = info.seat
    np.testing.assert_allclose(seat.center, [2.0, 1.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(seat.sit_target, [2.0, 1.0, 0.55], atol=1e-12)  # 5 cm above the seat top
    np.testing.assert_allclose(seat.facing, [0.0, 1.0], atol=1e-12)  # the chair's +x turned by 90 deg
    assert seat.facing_yaw == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(seat.front_center, [2.0, 1.24], atol=1e-12)
    assert info.goal_yaw == pytest.approx(math.pi / 2) and info.yaw == pytest.approx(math.pi / 2)
    # the seat geom's top is at the seat height, centred on the seat record
    m = sm.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "obj:chair_1:seat")
    assert d.geom_xpos[g][2] + m.geom_size[g][2] == pytest.approx(0.5)
    np.testing.assert_allclose(d.geom_xpos[g][:2], seat.center[:2], atol=1e-12)
    # the back is behind the seat: on the -facing side
    gb = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "obj:chair_1:back")
    assert (d.geom_xpos[gb][:2] - seat.center[:2]) @ seat.facing < -0.2
    # 8 world corners enclose every geom's world AABB; footprint matches the corners' xy
    corners = info.bbox_corners
    assert corners.shape == (8, 3)
    lo, hi = corners.min(0), corners.max(0)
    for gid in info.geom_ids:
        c, hs = d.geom_xpos[gid], np.abs(d.geom_xmat[gid].reshape(3, 3)) @ m.geom_size[gid]
        if m.geom_type[gid] == mujoco.mjtGeom.mjGEOM_CYLINDER:
            hs = np.array([m.geom_size[gid][0]] * 2 + [m.geom_size[gid][1]])
        assert np.all(c - hs >= lo - 1e-9) and np.all(c + hs <= hi + 1e-9)
    assert corners[:, 2].min() == pytest.approx(0.0) and corners[:, 2].max() == pytest.approx(0.5 + 0.42)
    # corner order: x fastest, then y, then z, in the object frame
    local = (corners[:, :2] - [2.0, 1.0]) @ np.array([[0, -1], [1, 0]])  # world -> object frame (-90 deg)
    assert local[1, 0] > local[0, 0] and local[2, 1] > local[0, 1] and corners[4, 2] > corners[0, 2]
    inside = SM.point_polygon_distance(np.array([seat.center[:2], [2.0, 2.0]]), info.footprint)
    assert inside[0] < 0 < inside[1]


def test_seat_with_an_elevated_pose_and_a_sofa():
    s = scene(chair(pos=(0.0, -2.0, 0.1), yaw=-30.0), {"id": "sofa", "kind": "sofa",
                                                       "pose": {"position": [1.0, 2.0, 0.0], "yaw_deg": 180.0}})
    sm = SM.build_scene_model(s, use_cache=False)
    c = sm.objects["chair_1"].seat
    np.testing.assert_allclose(c.center, [0.0, -2.0, 0.55], atol=1e-12)
    np.testing.assert_allclose(c.sit_target[2], 0.60)
    sofa = sm.objects["sofa"].seat
    np.testing.assert_allclose(sofa.facing, [-1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(sofa.front_center, [1.0 - 0.30, 2.0], atol=1e-12)
    assert sm.objects["sofa"].seatable and sofa.width == pytest.approx(1.8)


def test_box_has_no_seat_and_bad_dims_name_the_field():
    sm = SM.build_scene_model(scene({"id": "b", "kind": "box", "size": [1, 1, 1], "pose": {"position": [3, 0, 0]}}),
                              use_cache=False)
    b = sm.objects["b"]
    assert b.seat is None and not b.seatable
    with pytest.raises(InputError) as e:
        b.require_seat()
    assert e.value.loc == ["scene", "objects", 0]
    with pytest.raises(InputError) as e:
        SM.build_scene_model(scene({"id": "c", "kind": "chair", "pose": {"position": [3, 0, 0]},
                                    "dims": {"seat_height": 1.4}}), use_cache=False)
    assert e.value.loc == ["scene", "objects", 0, "dims", "seat_height"]


def test_mesh_object_becomes_hull_geoms_with_a_seat():
    f = F.build_furniture("stool", F.default_dims("stool").replace(round_seat=False, seat_depth=0.4,
                                                                     seat_width=0.4))
    raw = f.visual.export(file_type="obj")
    raw = raw.encode() if isinstance(raw, str) else raw
    obj = {"id": "m1", "kind": "mesh", "pose": {"position": [1.0, 2.0, 0.0], "yaw_deg": 90.0},
           "mesh": {"data": base64.b64encode(raw).decode(), "format": "obj"}}
    sm = SM.build_scene_model(scene(obj), use_cache=False)
    info = sm.objects["m1"]
    m = sm.model
    names = geom_names(m)
    assert len(info.geom_ids) == len(f.parts) and m.nmesh == len(f.parts)
    for k, g in enumerate(info.geom_ids):
        assert names[g] == f"obj:m1:hull{k}" and m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH
        assert m.geom_condim[g] == 3
    assert info.seat is not None
    np.testing.assert_allclose(info.seat.center[:2], [1.0, 2.0], atol=0.03)
    assert info.seat.center[2] == pytest.approx(0.46, abs=0.01)
    assert info.seat.sit_target[2] == pytest.approx(info.seat.center[2] + 0.05)
    np.testing.assert_allclose(info.goal_pos[:2], info.seat.center[:2])
    # the hulls sit where the mesh is: world AABB of the geoms matches the posed bbox
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    tops = [d.geom_xpos[g][2] for g in info.geom_ids]
    assert max(tops) < 0.47 and info.bbox_corners[:, 2].max() == pytest.approx(0.46, abs=1e-6)


def test_contacts_are_attributed_to_objects():
    s = scene({"id": "crate", "kind": "box", "size": [0.4, 0.4, 0.4], "pose": {"position": [0.3, 0.0, 0.0]}},
              start=(-2.0, 0.0))
    sm = SM.build_scene_model(s, use_cache=False)
    m = sm.model
    d = mujoco.MjData(m)
    d.qpos[:H.QPOS_SIZE] = H.standing_qpos(0.2, 0.0)  # the legs stand inside the crate
    mujoco.mj_forward(m, d)
    hits = {(int(m.geom_bodyid[g1] or m.geom_bodyid[g2]), int(max(sm.geom_object[g1], sm.geom_object[g2])))
            for g1, g2 in d.contact.geom}
    shins = {H.BODY_NAMES.index("right_shin") + 1, H.BODY_NAMES.index("left_shin") + 1}
    assert any(b in shins and o == sm.objects["crate"].index for b, o in hits)
    assert (d.contact.dist < 0).any()


def test_cache_by_content_not_by_start():
    SM.clear_cache()
    a = SM.build_scene_model(scene(chair(), start=(0.0, 0.0)))
    b = SM.build_scene_model(scene(chair(), start=(-1.0, -3.0)))  # another start, same objects
    assert a is b
    c = SM.build_scene_model(scene(chair(yaw=45.0)))
    assert c is not a and c.content_hash != a.content_hash
    info = SM.cache_info()
    assert info["hits"] == 1 and info["misses"] == 2 and info["size"] == 2


def test_a_sofa_has_one_seat_per_place_numbered_from_the_sitter_s_left():
    sm = SM.build_scene_model(scene({"id": "sofa_1", "kind": "sofa", "dims": {"seat_width": 1.8},
                                     "pose": {"position": [1.0, 2.0, 0.0], "yaw_deg": 90.0}}), use_cache=False)
    info = sm.objects["sofa_1"]
    assert len(info.seats) == 3 and info.require_seat(place=1).center == pytest.approx(info.seat.center)
    # facing +y (yaw 90): the sitter's left is -x, so seat 0 is at the -x end
    xs = [s.center[0] for s in info.seats]
    assert xs == pytest.approx([0.4, 1.0, 1.6]) and all(s.facing_yaw == pytest.approx(math.pi / 2) for s in info.seats)
    assert all(s.width == pytest.approx(0.6) for s in info.seats)
    with pytest.raises(InputError, match="no seat 3"):
        info.require_seat(place=3)
    chair_info = SM.build_scene_model(scene(chair()), use_cache=False).objects["chair_1"]
    assert len(chair_info.seats) == 1 and chair_info.require_seat(place=0) is chair_info.seat
