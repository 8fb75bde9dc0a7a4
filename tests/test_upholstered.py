"""Upholstered furniture (simulation.upholstered): the families and their split,
the pieces as meshes (exact convex parts, no decomposition), the seat search finding
every place of a mesh sofa, and the sit/get-up envs holding the pieces."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import trimesh

from simulation import furniture as F
from simulation import meshes as M
from simulation import scene_model as SM
from simulation import upholstered as U
from services.schemas import Scene


@pytest.fixture(autouse=True)
def _dirs(mesh_dirs):
    return mesh_dirs


def _yaw_error(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def _turned(piece: U.UpholsteredPiece, position, yaw_deg: float):
    """The piece with its mesh turned and moved in its own file (as a modelling tool
    may leave it), and its true seats moved with it."""
    v = F.pose_points(np.asarray(piece.visual.vertices), position, yaw_deg)
    turned = dataclasses.replace(piece, visual=trimesh.Trimesh(v, piece.visual.faces, process=False))
    return turned, [s.posed(position, yaw_deg) for s in piece.seats]


def _found_places(piece: U.UpholsteredPiece, **write) -> tuple[M.SeatLayout, M.MeshAsset]:
    asset = M.load_mesh_object(U.mesh_object(piece, "p", **write))
    return M.find_seat_layout(asset.mesh), asset


# ---------------------------------------------------------------------------
# Families
# ---------------------------------------------------------------------------


def test_random_pieces_stay_in_the_issue_s_ranges():
    for family in U.FAMILIES:
        for i in range(40):
            p = U.random_params(family, np.random.default_rng([9, i]))
            assert not U.params_problems(family, p), (family, p)
            assert 0.30 <= p["seat_height"] <= 0.50 and p["seat_depth"] <= 0.65
            assert p.get("back_angle_deg", 0.0) <= 25.0
            if family == "club_armchair":
                assert 0.30 <= p["seat_height"] <= 0.40 and p["arm_width"] >= 0.18
            if family in ("cushion_sofa", "loveseat"):
                overall = p["cushions"] * p["cushion_width"] + (p["cushions"] + 1) * p["cushion_gap"] + 2 * p["arm_width"]
                lo, hi = (1.4, 3.2) if family == "cushion_sofa" else (1.2, 1.6)
                assert lo - 0.01 <= overall <= hi + 0.01 and 2 <= p["cushions"] <= 4, (family, overall, p)


@pytest.mark.parametrize("family", U.FAMILIES)
def test_every_family_builds_convex_parts_and_seats_from_the_sitter_s_left(family):
    piece = U.upholstered_split("test", 1, family=family)[0].build()
    assert 0 < len(piece.parts) <= U.MAX_PARTS
    for part in piece.parts:
        assert part.hull.is_convex and part.hull.volume > 0
    lo, hi = piece.bounds()
    assert lo[2] == pytest.approx(0.0, abs=1e-9)  # on the floor
    assert piece.seats and all(0.30 <= s.height <= 0.50 for s in piece.seats)
    main = [s for s in piece.seats if abs(s.facing_yaw_deg) < 1e-9]
    ys = [s.center[1] for s in main]
    assert ys == sorted(ys, reverse=True)  # the main run (facing +x) from its left (+y) to its right
    assert piece.seat.center[:2] == pytest.approx((0.0, 0.0), abs=1e-9)  # the origin is under the main seat


def test_a_corner_sofa_s_runs_face_their_own_ways_and_its_corner_is_no_place():
    piece = U.build_piece("corner_sofa", {"cushions": 3, "cushions_b": 2, "side": "left"})
    yaws = [round(s.facing_yaw_deg) for s in piece.seats]
    assert yaws == [-90, -90, 0, 0, 0]  # round the L: the second run's far end first, then the main run
    corner = next(p for p in piece.parts if p.name == "a_seat_cushion0")  # the main run's left-most cushion
    c = corner.points.mean(axis=0)
    assert all(math.hypot(s.center[0] - c[0], s.center[1] - c[1]) > 0.3 for s in piece.seats)
    right = U.build_piece("corner_sofa", {"cushions": 2, "cushions_b": 1, "side": "right"})
    assert [round(s.facing_yaw_deg) for s in right.seats] == [0, 0, 90]


def test_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match="club_armchair seat_height must be a number between 0.2 and 0.8"):
        U.build_piece("club_armchair", {"seat_height": 1.4})
    with pytest.raises(ValueError, match="corner_sofa cushions_b must be a whole number"):
        U.build_piece("corner_sofa", {"cushions_b": 1.5})
    with pytest.raises(ValueError, match="arm_style must be one of box, rolled, none"):
        U.build_piece("cushion_sofa", {"arm_style": "winged"})
    with pytest.raises(ValueError, match="chaise_depth is not a ottoman parameter"):
        U.build_piece("ottoman", {"chaise_depth": 1.2})
    with pytest.raises(ValueError, match="unknown upholstered family 'futon'"):
        U.build_piece("futon")


def test_the_split_is_fixed_disjoint_and_holds_the_club_armchair_out():
    test = U.upholstered_split("test", 14)
    assert [s.family for s in test[:7]] == list(U.FAMILIES)
    assert U.upholstered_split("test", 5) == test[:5]  # prefixes are stable
    train = U.upholstered_split("train", 15)
    assert {s.family for s in train} == set(U.TRAIN_FAMILIES)
    assert "club_armchair" not in {s.family for s in train}
    for family in U.TRAIN_FAMILIES:
        a = U.upholstered_split("train", 20, family=family)
        b = U.upholstered_split("test", 20, family=family)
        assert not [p for p in a if p.params in [q.params for q in b]]
    with pytest.raises(ValueError, match="club_armchair is held out for test"):
        U.upholstered_split("train", 3, family="club_armchair")


# ---------------------------------------------------------------------------
# The mesh path
# ---------------------------------------------------------------------------


def test_a_piece_written_as_a_mesh_is_its_parts_without_a_decomposition(monkeypatch):
    def no_coacd(*a, **k):
        raise AssertionError("a convex decomposition ran")

    monkeypatch.setattr(M, "_run_coacd", no_coacd)
    piece = U.build_piece("chaise_sofa", {"arm_style": "rolled", "back_angle_deg": 22.0})
    for write in (dict(unit="cm", up_axis="y"), dict(fmt="glb"), dict(fmt="stl", unit="mm")):
        obj = U.mesh_object(piece, "p", **write)
        asset = M.load_mesh_object(obj)
        assert np.allclose(asset.mesh.bounds, piece.bounds(), atol=1e-5), write
        hulls = asset.hulls(cache=False)
        assert len(hulls) == len(piece.parts)
        assert sum(h.volume for h in hulls) == pytest.approx(sum(p.hull.volume for p in piece.parts), rel=1e-4)


# ---------------------------------------------------------------------------
# Seat search on meshes
# ---------------------------------------------------------------------------


def test_a_three_cushion_sofa_mesh_gives_its_three_cushions_facing_square_to_the_back():
    sofa = U.build_piece("cushion_sofa", {"cushions": 3, "arm_style": "rolled", "back_angle_deg": 18.0,
                                          "cushion_width": 0.68})
    # drawn in centimetres, y up, turned 27 degrees and off the origin in its own file
    turned, truth = _turned(sofa, (0.4, -0.3, 0.0), 27.0)
    layout, _ = _found_places(turned, unit="cm", up_axis="y")
    assert len(layout.places) == 3
    for found, true in zip(layout.places, truth):
        assert math.dist(found.center[:2], true.center[:2]) < 0.03
        assert _yaw_error(found.facing_yaw_deg, true.facing_yaw_deg) < 3.0
        assert found.height == pytest.approx(true.height, abs=0.01)
        assert found.width == pytest.approx(true.width, abs=0.05) and found.depth == pytest.approx(true.depth, abs=0.05)
    whole = sofa.seat.posed((0.4, -0.3, 0.0), 27.0)
    assert math.dist(layout.seat.center[:2], whole.center[:2]) < 0.03
    assert _yaw_error(layout.seat.facing_yaw_deg, whole.facing_yaw_deg) < 3.0
    assert layout.seat.width == pytest.approx(whole.width, abs=0.06)


def test_a_corner_sofa_mesh_s_seats_face_their_two_ways():
    corner = U.build_piece("corner_sofa", {"cushions": 2, "cushions_b": 2, "side": "right"})
    turned, truth = _turned(corner, (0.0, 0.0, 0.0), -64.0)
    layout, _ = _found_places(turned, unit="cm", up_axis="y")
    assert len(layout.places) == len(truth) == 4  # not the corner
    for found, true in zip(layout.places, truth):
        assert math.dist(found.center[:2], true.center[:2]) < 0.03
        assert _yaw_error(found.facing_yaw_deg, true.facing_yaw_deg) < 3.0
    assert {round(_yaw_error(p.facing_yaw_deg, -64.0)) for p in layout.places} == {0, 90}


def test_a_chaise_is_no_place_and_a_club_armchair_is_one():
    chaise = U.build_piece("chaise_sofa", {"cushions": 2, "side": "right", "chaise_arm": True})
    layout, _ = _found_places(chaise)
    assert [s.center[:2] for s in layout.places] == [pytest.approx(s.center[:2], abs=0.03) for s in chaise.seats]
    club = U.build_piece("club_armchair", {"seat_height": 0.38, "arm_width": 0.28, "seat_depth": 0.64})
    layout, _ = _found_places(club)
    (place,) = layout.places
    assert math.dist(place.center[:2], club.seat.center[:2]) < 0.03 and _yaw_error(place.facing_yaw_deg, 0.0) < 3.0


def test_a_scene_lists_a_mesh_sofa_s_places_in_the_world():
    corner = U.build_piece("corner_sofa", {"cushions": 2, "cushions_b": 1, "side": "left"})
    obj = U.mesh_object(corner, "corner", position=(1.0, 2.0, 0.0), yaw_deg=30.0, unit="cm", up_axis="y")
    scene = Scene.model_validate({"character": {"position": [-2.0, -2.0]}, "objects": [obj]})
    info = SM.build_scene_model(scene, use_cache=False).objects["corner"]
    truth = [s.posed((1.0, 2.0, 0.0), 30.0) for s in corner.seats]
    assert len(info.seats) == len(truth) == 3
    for rec, true in zip(info.seats, truth):
        assert math.dist(rec.center[:2], true.center[:2]) < 0.03
        assert _yaw_error(math.degrees(rec.facing_yaw), true.facing_yaw_deg) < 3.0
        assert rec.sit_target[2] == pytest.approx(true.height + F.SIT_TARGET_OFFSET, abs=0.01)
    assert info.require_seat(place=2) is info.seats[2]
    main = corner.seat.posed((1.0, 2.0, 0.0), 30.0)  # the whole seat: the main run's
    assert math.dist(info.seat.center[:2], main.center[:2]) < 0.03


# ---------------------------------------------------------------------------
# Training and evaluation
# ---------------------------------------------------------------------------


def test_the_sit_env_holds_upholstered_pieces_and_steps():
    from simulation import humanoid as H
    from training.env import BatchedEnv
    from training.motion_lib import MotionLibrary
    from training.tasks.sit import MESH_SLOTS, SitTask

    task = SitTask(objects_per_kind=1, kinds=("chair",), families=("loveseat",), pieces_per_family=1,
                   penetration_penalty=1.0)
    assert [o.furniture.kind for o in task.objects] == ["chair", "loveseat", "loveseat"]  # a loveseat's two places
    assert task.objects[1].target[1] == pytest.approx(-task.objects[2].target[1]) != 0.0
    assert task.slots == MESH_SLOTS
    env = BatchedEnv(task, MotionLibrary.from_dir(tags=("idle",)), 6, nthread=1)
    try:
        sensors = {m.nsensordata for m in env.models}
        assert sensors == {2 * sum(MESH_SLOTS.values())}  # one contact sensor per geom slot, every model alike
        rng = np.random.default_rng(0)
        state = env.initial_state(rng)
        hold = np.clip(H.target_to_action(H.standing_qpos()[7:H.QPOS_SIZE]), -1.0, 1.0)
        for _ in range(5):
            state, out = env.step(rng, state, np.tile(hold, (6, 1)))
        assert np.isfinite(out.obs).all() and np.isfinite(state.physics).all()
    finally:
        env.close()
    with pytest.raises(ValueError, match="held out for test"):
        SitTask(kinds=(), families=("club_armchair",))


def test_eval_family_picks_one_family_s_held_out_objects():
    from training.evaluate import family_objects, interaction_task

    assert family_objects(None) == {} and family_objects("stool") == {"kinds": ("stool",)}
    task = interaction_task("sit", 2.0, family="ottoman")
    assert {o.furniture.kind for o in task.objects} == {"ottoman"} and len(task.objects) >= 10
    with pytest.raises(ValueError, match="unknown family 'futon'"):
        family_objects("futon")
