import base64
import json
import math
import socket
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import trimesh

from planner import PlanningError
from planner.astar import astar, line_of_sight, smooth_path
from planner.grid import build_grid
from planner.plan import PlanOptions, ScenePlanner, plan_path, plan_to_seat, standing_spot
from planner.scene import object_footprints, scene_obstacles
from planner.trajectory import timed_trajectory
from services.errors import InputError
from simulation.furniture import Seat

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def _cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("INTERSCENE_CACHE_DIR", str(tmp_path / "cache"))


def box(id_, x, y, sx, sy, sz=1.0, yaw=0.0, z=0.0):
    return {"id": id_, "kind": "box", "size": [sx, sy, sz], "pose": {"position": [x, y, z], "yaw_deg": yaw}}


def scene(objects, start=(0.0, 0.0), bounds=None):
    s = {"objects": objects, "character": {"position": list(start), "yaw_deg": 0.0}}
    if bounds is not None:
        s["bounds"] = {"min": list(bounds[0]), "max": list(bounds[1])}
    return s


def wall_with_gap(gap, x=0.0, y0=-4.0, y1=4.0, thickness=0.1, centre=0.0):
    """A wall along y at x, with an opening of `gap` metres centred at y = centre."""
    lo, hi = centre - gap / 2, centre + gap / 2
    return [box("wall_a", x, (y0 + lo) / 2, thickness, lo - y0, 2.5),
            box("wall_b", x, (hi + y1) / 2, thickness, y1 - hi, 2.5)]


def assert_collision_free(grid, pts):
    pts = np.asarray(pts)
    for a, b in zip(pts[:-1], pts[1:]):
        assert line_of_sight(grid, a, b), (a, b)


# ---------------------------------------------------------------------------
# Footprints and grid
# ---------------------------------------------------------------------------


def test_height_band_decides_what_blocks():
    objs = [box("table", 0, 0, 1.2, 0.8, 0.75), box("rug", 3, 0, 2, 2, 0.02),
            box("shelf_high", 0, 3, 1, 0.3, 0.2, z=1.9), box("lamp_shade", 3, 3, 0.4, 0.4, 0.3, z=1.5)]
    polys = {o["id"]: object_footprints(o) for o in objs}
    assert len(polys["table"]) == 1 and len(polys["lamp_shade"]) == 1
    assert polys["rug"] == [] and polys["shelf_high"] == []
    rot = object_footprints(box("b", 1, 1, 2, 1, yaw=90))[0]
    assert np.allclose(rot.min(axis=0), (0.5, 0.0)) and np.allclose(rot.max(axis=0), (1.5, 2.0))


def test_chair_footprint_and_mesh_hulls_sliced_to_band():
    chair = {"id": "c", "kind": "chair", "pose": {"position": [1.0, 2.0, 0.0], "yaw_deg": 90.0}}
    polys = object_footprints(chair)
    pts = np.concatenate(polys)
    # rotated by 90 deg: the back (behind the seat, -x in the object frame) is at -y
    assert pts[:, 1].min() == pytest.approx(2.0 - 0.22 - 0.04, abs=1e-6)
    assert pts[:, 0].max() == pytest.approx(1.0 + 0.23, abs=1e-6)
    # a mesh "table": top slab 0.70-0.75 on four legs, and a floating canopy above the band
    parts = [trimesh.creation.box([1.0, 0.6, 0.05], trimesh.transformations.translation_matrix([0, 0, 0.725]))]
    for sx in (-1, 1):
        for sy in (-1, 1):
            parts.append(trimesh.creation.box([0.05, 0.05, 0.7],
                                              trimesh.transformations.translation_matrix([sx * 0.45, sy * 0.25, 0.35])))
    parts.append(trimesh.creation.box([3, 3, 0.1], trimesh.transformations.translation_matrix([0, 0, 2.5])))
    mesh = trimesh.util.concatenate(parts)
    obj = {"id": "t", "kind": "mesh", "pose": {"position": [5.0, 0.0, 0.0], "yaw_deg": 0.0},
           "mesh": {"data": base64.b64encode(mesh.export(file_type="stl")).decode(), "format": "stl"}}
    polys = object_footprints(obj)
    assert len(polys) == 5  # top + legs; the canopy at 2.45-2.55 m is above the band
    allp = np.concatenate(polys)
    assert np.allclose(allp.min(axis=0), (4.5, -0.3), atol=1e-6)
    assert np.allclose(allp.max(axis=0), (5.5, 0.3), atol=1e-6)
    # a hull cut by the band: a tall slanted prism keeps only its part below 1.8 m
    tall = trimesh.convex.convex_hull(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0],
                                                [3, 0, 3], [4, 0, 3], [3, 1, 3], [4, 1, 3.0]]))
    from planner.scene import hull_band_polygon

    poly = hull_band_polygon(tall.vertices, tall.edges_unique, 0.05, 1.8)
    assert poly[:, 0].max() == pytest.approx(2.8, abs=1e-9) and poly[:, 0].min() == pytest.approx(0.05, abs=1e-9)


def test_inflation_catches_thin_legs():
    leg = np.array([[0.0, 0.0], [0.02, 0.0], [0.02, 0.02], [0.0, 0.02]]) + 0.513  # between cell centres
    g = build_grid([leg], (-1, -1, 2, 2), cell=0.05, radius=0.25)
    assert not g.is_free((0.52, 0.52))
    assert not g.is_free((0.52 + 0.26, 0.52))  # within 0.25 m of the leg's edge
    assert g.is_free((0.52 + 0.30, 0.52))
    # blocked area ~ area of the leg inflated by 0.25 m
    area = g.blocked.sum() * g.cell ** 2
    assert area == pytest.approx(math.pi * 0.25 ** 2 + 4 * 0.02 * 0.25 + 0.02 ** 2, rel=0.1)


# ---------------------------------------------------------------------------
# Search and smoothing
# ---------------------------------------------------------------------------


def test_path_around_obstacle_is_short_and_free():
    sp = ScenePlanner(scene([box("block", 2.0, 0.0, 1.0, 3.0, 1.0)], start=(0.0, 0.0)))
    r = sp.plan([4.0, 0.0])
    grid = sp.grid()
    assert_collision_free(grid, r.waypoints)
    assert np.allclose(r.waypoints[0], (0, 0)) and np.allclose(r.waypoints[-1], (4, 0))
    # around the 1 m x 3 m block: with 0.25 m inflation the shortest way is
    # 2 * hypot(1.25, 1.75) + 1.5 ~ 5.80 m; a little more for keeping clear of it
    assert 5.75 < r.length < 6.4
    assert max(abs(p[1]) for p in r.waypoints) >= 1.75


def test_no_zigzag_after_smoothing():
    # an open room: a diagonal walk is one straight segment
    g = build_grid([], (0, 0, 10, 10))
    cells, _, _ = astar(g, g.cell_of((1.0, 1.2)), g.cell_of((8.7, 6.3)))
    assert len(cells) > 100  # the raw grid path has many cells
    w = smooth_path(g, cells, (1.0, 1.2), (8.7, 6.3))
    assert len(w) == 2
    # a straight corridor 1.2 m wide, 10 m long: two vertices, and it stays centred
    walls = [np.array([[0, 1.0], [10, 1.0], [10, 1.1], [0, 1.1]]), np.array([[0, -0.1], [10, -0.1], [10, -0.2], [0, -0.2]])]
    g = build_grid(walls, (-0.5, -1, 10.5, 2))
    p = plan_path(g, (0.2, 0.45), (9.8, 0.45), round_radius=0.0)
    assert len(p.waypoints) == 2
    # an L-shaped corridor: few vertices, every segment line-of-sight free
    walls = [np.array([[-0.1, -0.1], [6, -0.1], [6, 0], [-0.1, 0]]), np.array([[-0.1, 1.2], [4.8, 1.2], [4.8, 1.3], [-0.1, 1.3]]),
             np.array([[6, -0.1], [6.1, -0.1], [6.1, 6], [6, 6]]), np.array([[4.8, 1.2], [4.9, 1.2], [4.9, 6], [4.8, 6]])]
    g = build_grid(walls, (-0.5, -0.5, 6.5, 6.5))
    p = plan_path(g, (0.3, 0.6), (5.45, 5.7), round_radius=0.0)
    assert 3 <= len(p.waypoints) <= 4
    assert_collision_free(g, p.waypoints)
    rounded = plan_path(g, (0.3, 0.6), (5.45, 5.7))
    assert_collision_free(g, rounded.waypoints)
    d = np.diff(rounded.waypoints, axis=0)
    turns = np.abs(np.diff(np.unwrap(np.arctan2(d[:, 1], d[:, 0]))))
    assert np.degrees(turns).max() < 30  # the 90 deg corner became an arc


def test_clearance_cost_keeps_paths_off_walls():
    # a 3 m wide hall with a wall along its left: the walk stays away from it
    walls = [np.array([[0, 0], [10, 0], [10, 0.1], [0, 0.1]]), np.array([[0, 3.0], [10, 3.0], [10, 3.1], [0, 3.1]])]
    g = build_grid(walls, (-0.5, -0.5, 10.5, 3.6))
    p = plan_path(g, (0.5, 1.0), (9.5, 1.0))
    assert all(g.clearance[g.cell_of(q)] >= 0.2 for q in p.waypoints)


def _crossing_y(points, x=0.0):
    for a, b in zip(points[:-1], points[1:]):
        if (a[0] - x) * (b[0] - x) <= 0 and a[0] != b[0]:
            t = (x - a[0]) / (b[0] - a[0])
            return a[1] + t * (b[1] - a[1])
    return None


def test_narrow_gaps():
    room = ((-3.0, -4.0), (3.0, 4.0))  # the wall spans the room: the opening is the only way
    door = ScenePlanner(scene(wall_with_gap(0.9, centre=1.0), start=(-2.0, -2.0), bounds=room))
    r = door.plan([2.0, -2.5])
    assert_collision_free(door.grid(), r.waypoints)
    y = _crossing_y(r.waypoints)
    assert y is not None and abs(y - 1.0) <= 0.45 - 0.25 + 1e-6  # through the 0.9 m door
    slit = ScenePlanner(scene(wall_with_gap(0.4), start=(-2.0, 0.0), bounds=room))
    with pytest.raises(PlanningError) as e:
        slit.plan([2.0, 0.0])
    assert e.value.kind == "no_path"
    # the same 0.4 m gap passes for a slimmer body
    thin = ScenePlanner(scene(wall_with_gap(0.4), start=(-2.0, 0.0), bounds=room), PlanOptions(radius=0.15))
    assert abs(_crossing_y(thin.plan([2.0, 0.0]).waypoints)) <= 0.05 + 1e-6


def test_blocked_start_snaps_or_fails():
    objs = [{"id": "c", "kind": "chair", "pose": {"position": [0.0, 0.0, 0.0], "yaw_deg": 0.0}},
            box("big", 5.0, 0.0, 3.0, 3.0)]
    sp = ScenePlanner(scene(objs, start=(0.3, 0.0)))
    # just got up from the chair: inside its inflated footprint, snapped to the edge
    r = sp.plan([2.0, 3.0])
    assert r.start_snapped and r.requested_start == (0.3, 0.0)
    assert np.linalg.norm(np.subtract(r.start, (0.3, 0.0))) < 0.5
    assert sp.grid().is_free(r.start)
    # the walk starts where the character is and steps out to the snapped start
    assert np.allclose(r.waypoints[0], (0.3, 0.0)) and np.allclose(r.waypoints[1], r.start)
    assert np.allclose(r.trajectory.positions[0], (0.3, 0.0))
    assert_collision_free(sp.grid(), r.waypoints[1:])
    with pytest.raises(PlanningError) as e:
        sp.plan([2.0, 3.0], start=(5.0, 0.0))  # in the middle of a 3 m block
    assert e.value.kind == "blocked_start"
    bounded = ScenePlanner(scene(objs, start=(0, 2), bounds=((-3, -3), (8, 3))))
    with pytest.raises(PlanningError) as e:
        bounded.plan([1.0, 1.0], start=(-5.0, 0.0))
    assert e.value.kind == "blocked_start" and "outside" in e.value.msg


def test_blocked_goal():
    sp = ScenePlanner(scene([box("big", 5.0, 0.0, 3.0, 3.0)], start=(0, 0)))
    with pytest.raises(PlanningError) as e:
        sp.plan([5.0, 0.5])
    assert e.value.kind == "blocked_goal"
    with pytest.raises(PlanningError) as e:
        sp.plan([3.4, 0.0])  # outside the box but within the body radius of it
    assert e.value.kind == "blocked_goal"
    # a goal in a closed room is unreachable
    room = [box("n", 10, 2, 3, 0.1, 2), box("s", 10, -1, 3, 0.1, 2), box("e", 11.5, 0.5, 0.1, 3, 2),
            box("w", 8.5, 0.5, 0.1, 3, 2)]
    sp = ScenePlanner(scene(room, start=(0, 0)))
    with pytest.raises(PlanningError) as e:
        sp.plan([10.0, 0.5])
    assert e.value.kind == "no_path"


def test_standing_spot_and_plan_to_seat():
    seat = Seat(center=(2.0, 1.0, 0.45), facing_yaw_deg=90.0, height=0.45, depth=0.44, width=0.46,
                front_offset=0.22)
    assert standing_spot(seat.center, 90.0, 0.22) == pytest.approx((2.0, 1.0 + 0.22 + 0.55))
    chair = {"id": "c", "kind": "chair", "pose": {"position": [2.0, 1.0, 0.0], "yaw_deg": 90.0}}
    sp = ScenePlanner(scene([chair], start=(0.0, -1.0)))
    r = sp.plan({"object": "c"})
    assert r.goal_kind == "seat" and r.goal == pytest.approx((2.0, 1.77), abs=1e-6)
    assert r.face_yaw_deg == pytest.approx(-90.0)
    assert_collision_free(sp.grid(), r.waypoints)
    # a wall right in front of the chair: the spot moves aside but stays in front
    wall = box("w", 2.0, 1.9, 0.8, 0.1, 1.5)
    sp = ScenePlanner(scene([chair, wall], start=(0.0, -1.0)))
    g = sp.grid()
    r = sp.plan("c")
    gx, gy = r.goal
    assert g.is_free(r.goal) and gy > 1.0 + 0.22 + 0.15
    assert abs(math.degrees(math.atan2(gy - 1.0, gx - 2.0)) - 90.0) <= 70.0
    # a long wall 0.3 m in front of the seat: the free spots behind that wall
    # cannot reach the seat, so there is no standing spot
    blocked = [chair, box("w1", 2.0, 1.55, 4.0, 0.1, 1.5)]
    sp = ScenePlanner(scene(blocked, start=(0.0, -1.0)))
    assert sp.grid().is_free((2.0, 1.9))
    with pytest.raises(PlanningError) as e:
        sp.plan("c")
    assert e.value.kind == "blocked_goal"
    # a seat with nothing in front plans directly with plan_to_seat
    g = build_grid([], (-3, -3, 3, 3))
    p = plan_to_seat(g, (0.0, 0.0), Seat((0.0, 2.0, 0.45), -90.0, 0.45, 0.4, 0.4, 0.2))
    assert p.goal == pytest.approx((0.0, 2.0 - 0.2 - 0.55))


def test_goal_objects_and_input_errors():
    objs = [box("table", 3.0, 0.0, 1.2, 0.8, 0.75)]
    sp = ScenePlanner(scene(objs, start=(0.0, 0.0)))
    r = sp.plan("table")
    assert r.goal_kind == "object"
    assert abs(r.goal[0] - (2.4 - 0.25)) <= 0.05 and abs(r.goal[1]) <= 0.05  # just outside the inflation
    with pytest.raises(InputError) as e:
        sp.plan("sofa")
    assert e.value.loc == ["goal", "object"]
    with pytest.raises(InputError):
        sp.plan({"point": [1, 2], "object": "table"})
    with pytest.raises(InputError):
        sp.plan([float("nan"), 0])
    crate = trimesh.creation.box([1.0, 1.0, 1.0], trimesh.transformations.translation_matrix([0, 0, 0.5]))
    mesh_obj = {"id": "crate", "kind": "mesh", "pose": {"position": [0.0, 3.0, 0.0], "yaw_deg": 0.0},
                "mesh": {"data": base64.b64encode(crate.export(file_type="stl")).decode(), "format": "stl"}}
    r = ScenePlanner(scene([mesh_obj], start=(0.0, 0.0))).plan("crate")  # no seat on it: walk up to it
    assert r.goal_kind == "object" and abs(r.goal[1] - (2.5 - 0.25)) <= 0.05
    mesh_obj["seat"] = {"position": [0.0, 0.0, 5.0], "facing_yaw_deg": 0.0}
    with pytest.raises(InputError) as e:
        ScenePlanner(scene([mesh_obj], start=(0.0, 0.0))).plan("crate")
    assert e.value.loc == ["scene", "objects", 0, "seat", "position"]
    far = ScenePlanner(scene([box("x", 400.0, 400.0, 1, 1)], start=(-400.0, -400.0)))
    with pytest.raises(InputError) as e:
        far.plan([0.0, 0.0])
    assert e.value.loc == ["scene", "bounds"] and "cells" in e.value.msg
    bad = {"id": "c", "kind": "chair", "pose": {"position": [0, 0, 0]}, "dims": {"seat_height": 0.01}}
    with pytest.raises(InputError) as e:
        scene_obstacles([box("x", 5, 5, 1, 1), bad])
    assert e.value.loc == ["scene", "objects", 1, "dims", "seat_height"]


def test_plan_through_user_waypoints():
    room = ((-3.0, -4.0), (3.0, 4.0))
    sp = ScenePlanner(scene(wall_with_gap(0.9, centre=1.0), start=(-2.0, -2.0), bounds=room))
    # straight legs stay as given; the leg through the wall is re-planned through the door
    r = sp.plan_through([[-2.0, 2.0], [2.0, 2.0], [2.0, -2.0]])
    assert r.goal_kind == "path" and np.allclose(r.waypoints[-1], (2.0, -2.0))
    assert_collision_free(sp.grid(), r.waypoints)
    y = _crossing_y(r.waypoints)
    assert abs(y - 1.0) <= 0.2 + 1e-6
    assert np.linalg.norm(np.diff(r.trajectory.positions, axis=0), axis=1).max() <= 0.1 + 1e-9
    with pytest.raises(PlanningError) as e:
        sp.plan_through([[-2.0, 2.0], [0.0, -2.0]])  # inside the wall
    assert e.value.kind == "blocked_goal" and "point 1" in e.value.msg
    with pytest.raises(InputError) as e:
        sp.plan_through([[-2.0, 2.0], ["a", 1]], loc=["instruction", "actions", 1, "path"])
    assert e.value.loc == ["instruction", "actions", 1, "path", 1]


# ---------------------------------------------------------------------------
# Trajectory
# ---------------------------------------------------------------------------


def test_trajectory_spacing_and_speed():
    path = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0]])
    t = timed_trajectory(path, speed=1.0, accel=0.8, dt=0.1)
    assert np.allclose(np.diff(t.times), 0.1)
    step = np.linalg.norm(np.diff(t.positions, axis=0), axis=1)
    assert step.max() <= 0.1 + 1e-9  # never faster than 1 m/s
    assert step[:3].max() < 0.05 and step[-3:].max() < 0.05  # gentle start and stop
    assert np.allclose(t.positions[0], (0, 0)) and np.allclose(t.positions[-1], (4, 3))
    assert t.length == pytest.approx(7.0)
    # trapezoid: 2 * 1.25 s ramps + (7 - 1.25) m at 1 m/s
    assert t.duration == pytest.approx(2.5 + 5.75)
    assert len(t) == math.ceil(t.duration / 0.1) + 1
    assert np.count_nonzero(np.isclose(step, 0.1, atol=1e-6)) > 40  # mostly at walking speed
    slow = timed_trajectory(path, speed=0.5)
    assert np.linalg.norm(np.diff(slow.positions, axis=0), axis=1).max() <= 0.05 + 1e-9
    short = timed_trajectory(np.array([[0, 0], [0.3, 0]]))
    assert short.speeds.max() < 1.0 and np.allclose(short.positions[-1], (0.3, 0))
    still = timed_trajectory(np.array([[1.0, 2.0]]))
    assert len(still) == 1 and still.duration == 0.0
    d = t.to_dict()
    assert json.loads(json.dumps(d))["dt"] == 0.1 and len(d["positions"]) == len(t)


def test_plan_result_carries_trajectory_options():
    sp = ScenePlanner(scene([], start=(0, 0)), PlanOptions(speed=0.5, dt=0.2))
    r = sp.plan([3.0, 0.0])
    assert np.allclose(np.diff(r.trajectory.times), 0.2)
    assert np.linalg.norm(np.diff(r.trajectory.positions, axis=0), axis=1).max() <= 0.1 + 1e-9


# ---------------------------------------------------------------------------
# Service and client
# ---------------------------------------------------------------------------


def _demo_scene():
    return scene([{"id": "chair_1", "kind": "chair", "pose": {"position": [2.0, 0.0, 0.0], "yaw_deg": 180.0}},
                  box("table", 0.0, 1.5, 1.2, 0.8, 0.75)], start=(-1.5, -1.0))


def test_http_service_with_testclient():
    from fastapi.testclient import TestClient

    from planner.service import get_app

    c = TestClient(get_app())
    assert c.get("/healthz").json()["status"] == "ok"
    r = c.post("/v1/plan", json={"scene": _demo_scene(), "goal": {"object": "chair_1"}})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["goal_kind"] == "seat" and body["trajectory"]["dt"] == 0.1
    assert body["goal"] == pytest.approx([2.0 - 0.22 - 0.55, 0.0], abs=1e-4)
    assert len(body["trajectory"]["positions"]) == len(body["trajectory"]["times"])
    r = c.post("/v1/plan", json={"scene": _demo_scene(), "goal": {"point": [0.0, 1.5]}})
    assert r.status_code == 409 and r.json()["detail"]["kind"] == "blocked_goal"
    r = c.post("/v1/plan", json={"scene": _demo_scene(), "goal": {"object": "nope"}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["goal", "object"]
    bad = _demo_scene()
    bad["objects"][0]["pose"]["position"] = [2.0, "x", 0.0]
    r = c.post("/v1/plan", json={"scene": bad, "goal": {"point": [1, 1]}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"][:3] == ["scene", "objects", 0]
    r = c.post("/v1/plan", json={"scene": _demo_scene(), "goal": {"point": [1, 1]}, "options": {"speed": -1}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["options", "speed"]
    r = c.post("/v1/plan", json={"scene": _demo_scene(), "goal": {"path": [[-1.5, 1.0], [1.0, 1.0], [1.0, -1.0]]}})
    assert r.status_code == 200 and r.json()["goal_kind"] == "path" and r.json()["goal"] == [1.0, -1.0]
    r = c.post("/v1/plan", json={"scene": _demo_scene(), "goal": {"point": [1, 1], "path": [[1, 1]]}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["goal"]
    r = c.post("/v1/plan", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 422
    r = c.post("/v1/plan", content=b'{"scene": NaN}', headers={"content-type": "application/json"})
    assert r.status_code == 422


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_client_in_process_and_over_real_http():
    import uvicorn

    from planner import client
    from planner.service import get_app

    port = _free_port()
    server = uvicorn.Server(uvicorn.Config(get_app(), host="127.0.0.1", port=port, log_level="warning"))
    th = threading.Thread(target=server.run, daemon=True)
    th.start()
    try:
        deadline = time.monotonic() + 20
        while not server.started and time.monotonic() < deadline:
            time.sleep(0.05)
        assert server.started
        url = f"http://127.0.0.1:{port}"
        local = client.plan(_demo_scene(), "chair_1")
        remote = client.plan(_demo_scene(), "chair_1", url=url)
        assert np.allclose(local.trajectory.positions, remote.trajectory.positions, atol=1e-3)
        assert remote.goal == pytest.approx(local.goal, abs=1e-4)
        opts = {"speed": 0.7}
        assert client.plan(_demo_scene(), [1.0, -1.0], start=[-1.5, -1.0], options=opts, url=url).goal == (1.0, -1.0)
        for kw in ({}, {"url": url}):
            with pytest.raises(PlanningError) as e:
                client.plan(_demo_scene(), {"point": [0.0, 1.5]}, **kw)
            assert e.value.kind == "blocked_goal"
            with pytest.raises(InputError) as e:
                client.plan(_demo_scene(), "nope", **kw)
            assert e.value.loc == ["goal", "object"]
        # the schema models work as input too
        from services.schemas import Scene

        model = Scene.model_validate(_demo_scene())
        assert client.plan(model, "chair_1", url=url).goal == pytest.approx(local.goal, abs=1e-4)
        assert client.plan(model, "chair_1").goal == pytest.approx(local.goal, abs=1e-4)
    finally:
        server.should_exit = True
        th.join(timeout=10)


# ---------------------------------------------------------------------------
# Examples: every walk of every example is plannable
# ---------------------------------------------------------------------------


EXAMPLES = sorted(p.parent for p in (REPO / "examples").glob("*/scene.json"))


def test_examples_exist():
    names = {p.name for p in EXAMPLES}
    assert {"two_chairs", "living_room", "corridor_walk"} <= names


@pytest.mark.parametrize("folder", EXAMPLES, ids=lambda p: p.name)
def test_example_walks_are_plannable(folder):
    from services.schemas import Instruction, Scene, validate_job

    sc = Scene.model_validate(json.loads((folder / "scene.json").read_text()))
    ins = Instruction.model_validate(json.loads((folder / "instruction.json").read_text()))
    assert validate_job(sc, ins) == []
    sp = ScenePlanner(sc)
    pos = tuple(sc.character.position)
    legs = 0
    for act in ins.actions:
        if act.do == "sit":
            r = sp.plan({"object": act.object}, start=pos)
            seat = sp.seat(act.object)
            assert np.linalg.norm(np.subtract(r.goal, seat.center[:2])) < seat.front_offset + 0.9
            pos = tuple(seat.front_center)  # where the get-up leaves the character, roughly
        elif act.do == "walk_to":
            goal = {"object": act.object} if act.object is not None else {"point": list(act.position)}
            r = sp.plan(goal, start=pos)
            pos = r.goal
        elif act.do == "follow":
            grid = sp.grid()
            pts = [pos] + [tuple(p) for p in act.path]
            # a user path in an example is walkable as given: no leg needs re-planning
            assert all(line_of_sight(grid, a, b) for a, b in zip(pts[:-1], pts[1:]))
            r = sp.plan_through([list(p) for p in act.path], start=pos)
            pos = r.goal
        else:
            continue
        legs += 1
        assert_collision_free(sp.grid(), r.waypoints[1:] if r.start_snapped else r.waypoints)
        assert len(r.trajectory) >= 1
    assert legs >= 2


def test_compiled_and_numpy_rasterisation_agree(monkeypatch):
    import planner.grid as G

    objs = [box("t", 1.0, 1.0, 1.2, 0.8, 0.75, yaw=30.0),
            {"id": "s", "kind": "stool", "pose": {"position": [3.0, 1.0, 0.0], "yaw_deg": 0.0}},
            {"id": "c", "kind": "sofa", "pose": {"position": [2.0, 3.5, 0.0], "yaw_deg": 200.0}}]
    polys = [o.polygon for o in scene_obstacles(objs)]
    a = G.build_grid(polys, (-1, -1, 5, 5))
    monkeypatch.setattr(G, "HAVE_NUMBA", False)
    b = G.build_grid(polys, (-1, -1, 5, 5))
    assert (a.blocked == b.blocked).all() and a.blocked.any()


def test_polyline_free_and_contains_all_agree_with_their_one_segment_and_one_point_forms():
    """The scheduler checks a follow's path ahead with one polyline_free kernel call
    and one contains_all: the same answers as line_of_sight per segment and
    contains per point."""
    from planner.astar import line_of_sight, polyline_free
    from planner.grid import build_grid

    box = np.array([[1.0, 1.0], [2.0, 1.0], [2.0, 2.5], [1.0, 2.5]])
    grid = build_grid([box, box + [1.5, -0.5]], (-1.0, -1.0, 5.0, 4.0))
    rng = np.random.default_rng(5)
    outcomes = set()
    for _ in range(300):
        pts = np.cumsum(rng.normal(0.0, 0.4, (int(rng.integers(1, 16)), 2)), axis=0) + rng.uniform(-1, 5, 2)
        want = all(line_of_sight(grid, pts[k], pts[k + 1]) for k in range(len(pts) - 1))
        assert polyline_free(grid, pts) is want
        inside = all(grid.contains(p) for p in pts)
        assert grid.contains_all(pts) is inside
        outcomes.add((want, inside))
    assert len(outcomes) == 4  # blocked and free paths, inside and leaving the grid
