"""Seats of multi-seat objects (issue 22): numbered from the sitter's left, listed by
validation, picked by a sit action's `seat`, checked at submit, and used by the
scheduler as the sit target, the walk's standing spot and the get-up's seat."""
from __future__ import annotations

import numpy as np
import pytest

from planner.plan import ScenePlanner
from planner.scene import object_seats, seat_number_problems, seats_report
from services.errors import InputError
from services.schemas import Instruction, Scene
from simulation.scene_model import build_scene_model
from worker import scheduler as S

# A 3-seat sofa turned by -90 degrees (it faces -y, so its sitter's left is +x) and a chair.
SCENE = {
    "character": {"position": [0.0, 0.0], "yaw_deg": 0.0},
    "objects": [
        {"id": "sofa", "kind": "sofa", "dims": {"seat_width": 1.8},
         "pose": {"position": [0.0, 2.5, 0.0], "yaw_deg": -90.0}},
        {"id": "chair", "kind": "chair", "pose": {"position": [2.5, -1.0, 0.0], "yaw_deg": 90.0}},
    ],
}


@pytest.fixture(scope="module")
def world():
    scene = Scene.model_validate(SCENE)
    return scene, build_scene_model(scene), S.ScenePathPlanner(scene)


def expand(world, *acts, start=(0.0, 0.0)):
    scene, sm, planner = world
    return S.expand_actions(Instruction.model_validate({"actions": list(acts)}).actions, sm, planner, start)


def test_a_sofa_has_three_seats_from_the_sitters_left_and_a_chair_one(world):
    scene, sm, _ = world
    seats = object_seats(scene.objects[0])
    assert len(seats) == 3 and len(object_seats(scene.objects[1])) == 1
    facing = np.array(seats[0].facing)
    np.testing.assert_allclose(facing, [0.0, -1.0], atol=1e-9)
    left = np.array([-facing[1], facing[0]])  # the sitter's left: +x
    along = [float(np.dot(np.array(s.center[:2]) - [0.0, 2.5], left)) for s in seats]
    assert along == pytest.approx([0.6, 0.0, -0.6], abs=1e-6)
    # The scene model's records are the same seats.
    np.testing.assert_allclose([r.center for r in sm.objects["sofa"].seats], [s.center for s in seats], atol=1e-9)
    report = seats_report(scene)
    assert [r["seat"] for r in report["sofa"]] == [0, 1, 2] and len(report["chair"]) == 1
    assert report["sofa"][0]["position"] == pytest.approx([0.6, 2.5 + 0.0, 0.42], abs=0.05)
    assert report["sofa"][0]["facing_yaw_deg"] == pytest.approx(-90.0)


def test_a_seat_the_object_does_not_have_is_a_problem_at_the_field(world):
    scene, _, _ = world
    ins = Instruction.model_validate({"actions": [{"do": "sit", "object": "sofa", "seat": 2},
                                                  {"do": "sit", "object": "chair", "seat": 1},
                                                  {"do": "sit", "object": "sofa", "seat": 3}]})
    problems = seat_number_problems(scene, [(["instruction"], ins)])
    assert [p.loc for p in problems] == [["instruction", "actions", 1, "seat"], ["instruction", "actions", 2, "seat"]]
    assert "has 3 seat(s), numbered 0-2" in problems[1].msg and "no seat 3" in problems[1].msg


def test_sit_on_a_seat_walks_to_its_standing_spot_and_targets_it(world):
    _, sm, _ = world
    seats = sm.objects["sofa"].seats
    for place in (0, 2):
        steps = expand(world, {"do": "sit", "object": "sofa", "seat": place})
        walk, sit = steps
        assert sit.seat == place and walk.object_id == "sofa" and sit.label == f"sit on sofa seat {place}"
        end = walk.leg.trajectory[-1]
        # in front of that seat: along the sofa within a third of a place of its centre
        left = np.array([-seats[place].facing[1], seats[place].facing[0]])
        assert abs(float((end - seats[place].center[:2]) @ left)) < 0.2, (place, end)
        assert 0.3 < float((end - seats[place].front_center) @ seats[place].facing) < 1.0
        sched = S.Scheduler(steps, sm, None)
        assert sched.steps[1].to_dict()["seat"] == place


def test_default_seat_is_the_nearest_and_sitting_again_is_a_no_op(world):
    _, sm, _ = world
    # From beside the sofa's seat 2 end (x = -0.6), the nearest seat is 2; from x = +1, seat 0.
    steps = expand(world, {"do": "sit", "object": "sofa"}, {"do": "sit", "object": "sofa", "seat": 2},
                   {"do": "sit", "object": "sofa"}, start=(-1.5, 1.0))
    assert [(s.kind, s.seat) for s in steps] == [("walk", None), ("sit", 2)]
    assert expand(world, {"do": "sit", "object": "sofa"}, start=(1.0, 1.0))[-1].seat == 0
    assert S.step_seat(sm.objects["sofa"], None) is sm.objects["sofa"].seat
    steps = expand(world, {"do": "sit", "object": "sofa", "seat": 2}, {"do": "sit", "object": "sofa", "seat": 2},
                   {"do": "sit", "object": "chair", "seat": 0}, {"do": "sit", "object": "chair"})
    assert [(s.kind, s.seat) for s in steps if s.kind in ("sit", "getup")] == [("sit", 2), ("getup", 2), ("sit", None)]
    # Another seat of the same sofa: up, over, down; the get-up is from the seat sat on.
    steps = expand(world, {"do": "sit", "object": "sofa", "seat": 0}, {"do": "sit", "object": "sofa", "seat": 2})
    assert [(s.kind, s.seat) for s in steps if s.kind in ("sit", "getup")] == [("sit", 0), ("getup", 0), ("sit", 2)]
    getup = next(s for s in steps if s.kind == "getup")
    assert getup.label == "get up from sofa seat 0"
    np.testing.assert_allclose(steps[steps.index(getup) + 2].plan_start,
                               S.predicted_standing_spot(sm.objects["sofa"].seats[0]))


def test_expansion_names_the_seat_field(world):
    with pytest.raises(InputError) as exc:
        expand(world, {"do": "sit", "object": "sofa", "seat": 3})
    assert exc.value.loc == ["instruction", "actions", 0, "seat"] and "no seat 3" in exc.value.msg


def test_the_planner_takes_a_seat_and_refuses_one_the_object_lacks(world):
    scene, sm, _ = world
    sp = ScenePlanner(scene)
    seats = sm.objects["sofa"].seats
    ends = [sp.plan({"object": "sofa", "seat": n}, [0.0, 0.0]).goal for n in range(3)]
    assert ends[0][0] > ends[1][0] + 0.4 and ends[1][0] > ends[2][0] + 0.4
    assert abs(ends[0][0] - seats[0].center[0]) < 0.2
    with pytest.raises(InputError) as exc:
        sp.plan({"object": "sofa", "seat": 5}, [0.0, 0.0])
    assert exc.value.loc == ["goal", "seat"]


def test_submit_and_validate_check_and_report_seats(client):
    body = {"scene": SCENE, "instruction": {"actions": [{"do": "sit", "object": "sofa", "seat": 4}]}}
    r = client.post("/v1/jobs", json=body)
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert detail[0]["loc"] == ["instruction", "actions", 0, "seat"] and "no seat 4" in detail[0]["msg"]
    r = client.post("/v1/scenes/validate", json={"scene": SCENE})
    assert r.status_code == 200, r.text
    seats = r.json()["seats"]
    assert [s["seat"] for s in seats["sofa"]] == [0, 1, 2] and len(seats["chair"]) == 1
    r = client.post("/v1/jobs", json={**body, "instruction": {"actions": [{"do": "sit", "object": "sofa",
                                                                          "seat": -1}]}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"][-1] == "seat", r.text


def test_place_goal_frame_moves_the_whole_seat_onto_the_place():
    from simulation.observations import place_goal_frame

    # a plain sofa (seat front edge at the bounding box's front): the box moved sideways
    corners = np.array([[x, y, z] for z in (0.0, 0.8) for y in (-1.0, 1.0) for x in (-0.4, 0.4)])
    pos, yaw, moved = place_goal_frame(np.zeros(3), 0.0, corners, np.array([0.0, 0.0, 0.42]), 0.0,
                                       np.array([0.0, 0.6, 0.42]), 0.0, 0.4)
    np.testing.assert_allclose(pos, [0.0, 0.6, 0.0])
    np.testing.assert_allclose(moved, corners + [0.0, 0.6, 0.0], atol=1e-12)
    assert yaw == 0.0
    # a chaise reaching 1.2 m past the seat's front edge: the box stops 5 cm past it
    long = corners.copy()
    long[long[:, 0] > 0, 0] = 1.6
    _, _, moved = place_goal_frame(np.zeros(3), 0.0, long, np.zeros(3), 0.0, np.array([0.0, -0.3, 0.4]), 0.0, 0.4)
    np.testing.assert_allclose(moved[:, 0], np.tile([-0.4, 0.45], 4), atol=1e-12)
    np.testing.assert_allclose(moved[:, 1], np.tile([-1.3, -1.3, 0.7, 0.7], 2), atol=1e-12)
    # a chaise on one side (the bounding box 0.7 m wider to the left): the box is as
    # wide, but centred on the place
    wide = long.copy()
    wide[wide[:, 1] > 0, 1] = 1.7
    _, _, moved = place_goal_frame(np.zeros(3), 0.0, wide, np.zeros(3), 0.0, np.array([0.0, -0.3, 0.4]), 0.0, 0.4)
    np.testing.assert_allclose(moved[:, 1], np.tile([-1.65, -1.65, 1.05, 1.05], 2), atol=1e-12)
    # an L (main run along y facing +x, the other run out along +x at y > 0), a place
    # on the other run at (1.2, 0.6) facing -y: the box turns with it and spans the
    # L's extent along x, centred on the place
    ell = np.array([[x, y, z] for z in (0.0, 0.8) for y in (-1.0, 1.0) for x in (-0.4, 2.0)])
    pos, yaw, moved = place_goal_frame(np.zeros(3), 0.0, ell, np.zeros(3), 0.0, np.array([1.2, 0.6, 0.4]),
                                       -np.pi / 2, 0.4)
    np.testing.assert_allclose(pos, [1.2, 0.6, 0.0], atol=1e-12)
    assert yaw == pytest.approx(-np.pi / 2)
    facing, left = np.array([0.0, -1.0]), np.array([1.0, 0.0])
    rel = moved[:, :2] - [1.2, 0.6]
    np.testing.assert_allclose(rel @ facing, np.tile([-0.4, 0.45], 4), atol=1e-12)  # from the back to the front
    np.testing.assert_allclose(rel @ left, np.tile([-1.2, -1.2, 1.2, 1.2], 2), atol=1e-12)


@pytest.mark.parametrize("place", [0, 1, 2])
def test_the_sit_goal_of_a_seat_is_the_training_envs(place):
    """Serving (the scheduler's goal for a sit on seat n) and training (SitTask's goal
    for the same sofa's place n) give the policy the same observation."""
    from simulation import humanoid as H
    from simulation import furniture as F
    from simulation import observations as O
    from training.tasks.sit import SeatObject, SitTask

    dims = F.default_dims("sofa")
    sofa = F.build_furniture("sofa", dims)
    scene = Scene.model_validate({"character": {"position": [1.5, 0.3], "yaw_deg": 170.0}, "objects": [
        {"id": "sofa", "kind": "sofa", "dims": {k: getattr(dims, k) for k in F.DIM_FIELDS},
         "pose": {"position": [0.0, 0.0, 0.0], "yaw_deg": 0.0}}]})
    sm = build_scene_model(scene)
    qpos = np.zeros(H.QPOS_SIZE)
    qpos[:] = H.standing_qpos(1.5, 0.3, np.radians(170.0))
    bs = O.body_states(qpos[None], np.zeros((1, H.QVEL_SIZE)))
    step = S.Step(index=0, kind="sit", action_index=0, label="sit", object_id="sofa", seat=place,
                  timeout_s=S.SIT_TIMEOUT_S)
    sched = S.Scheduler([step], sm, None)
    sched.begin(0, bs)
    served = sched.goal(bs)
    task = SitTask(objects=[SeatObject.at_origin(sofa, sofa.seats[place])])
    trained = task.goal({"obj_index": np.array([0])}, bs, np.zeros(1, dtype=np.int64))
    np.testing.assert_allclose(served, trained, atol=1e-9)


def test_validation_lists_a_corner_sofa_meshs_seats_each_facing_its_own_way(client):
    import simulation.upholstered as U

    piece = U.upholstered_split("test", 1, family="corner_sofa")[0].build()
    obj = U.mesh_object(piece, "corner", position=(3.0, 3.0, 0.0), yaw_deg=30.0)
    scene = {"character": {"position": [0.0, 0.0], "yaw_deg": 0.0}, "objects": [obj]}
    r = client.post("/v1/scenes/validate", json={"scene": scene, "instruction": {
        "actions": [{"do": "sit", "object": "corner", "seat": len(piece.seats) - 1}]}})
    assert r.status_code == 200, r.text
    seats = r.json()["seats"]["corner"]
    assert len(seats) == len(piece.seats) >= 4
    yaws = sorted({round(s["facing_yaw_deg"]) for s in seats})
    assert len(yaws) == 2 and abs(((yaws[1] - yaws[0]) % 360) - 90) < 2, yaws  # the two runs, at right angles
    r = client.post("/v1/jobs", json={"scene": scene, "instruction": {
        "actions": [{"do": "sit", "object": "corner", "seat": len(piece.seats)}]}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["instruction", "actions", 0, "seat"], r.text


def test_the_planner_service_takes_a_seat():
    from fastapi.testclient import TestClient

    from planner.service import get_app

    c = TestClient(get_app())
    goals = []
    for n in (0, 2):
        r = c.post("/v1/plan", json={"scene": SCENE, "goal": {"object": "sofa", "seat": n}, "start": [0.0, 0.0]})
        assert r.status_code == 200 and r.json()["goal_kind"] == "seat", r.text
        goals.append(r.json()["goal"])
    assert goals[0][0] > goals[1][0] + 0.8  # seat 0 at the sitter's left: +x for this sofa
    r = c.post("/v1/plan", json={"scene": SCENE, "goal": {"object": "sofa", "seat": 3}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["goal", "seat"], r.text
    r = c.post("/v1/plan", json={"scene": SCENE, "goal": {"point": [1.0, 1.0], "seat": 1}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["goal"], r.text
