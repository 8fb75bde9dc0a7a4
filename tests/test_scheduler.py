"""The scheduler without policies: expansion of the user's actions into steps, and
the state machine's transitions driven with hand-made body states."""
from __future__ import annotations

import math

import numpy as np
import pytest

from simulation import humanoid as H
from simulation import observations as O
from services.errors import InputError
from simulation.scene_model import build_scene_model
from services.schemas import Instruction, Scene
from worker import scheduler as S

HEAD = H.BODY_NAMES.index("head")

SCENE = {
    "character": {"position": [0.0, 0.0], "yaw_deg": 0.0},
    "objects": [
        {"id": "chair_1", "kind": "chair", "pose": {"position": [2.5, 1.0, 0.0], "yaw_deg": 180.0}},
        {"id": "sofa", "kind": "sofa", "pose": {"position": [-1.5, 2.5, 0.0], "yaw_deg": -90.0}},
        {"id": "crate", "kind": "box", "size": [0.6, 0.6, 0.5], "pose": {"position": [1.5, -1.5, 0.0]}},
    ],
}


@pytest.fixture(scope="module")
def world():
    scene = Scene.model_validate(SCENE)
    sm = build_scene_model(scene)
    planner = S.ScenePathPlanner(scene)
    return scene, sm, planner


def actions(*acts) -> list:
    return Instruction.model_validate({"actions": list(acts)}).actions


def expand(world, *acts, start=(0.0, 0.0)):
    scene, sm, planner = world
    return S.expand_actions(actions(*acts), sm, planner, start)


def kinds(steps):
    return [(s.kind, s.action_index, s.inserted) for s in steps]


# ---------------------------------------------------------------------------
# Expansion
# ---------------------------------------------------------------------------


def test_two_sits_get_the_walks_and_the_get_up_in_between(world):
    steps = expand(world, {"do": "sit", "object": "chair_1"}, {"do": "sit", "object": "sofa"})
    assert kinds(steps) == [("walk", 0, True), ("sit", 0, False), ("getup", 1, True), ("idle", 1, True),
                            ("walk", 1, True), ("sit", 1, False)]
    assert [s.policy for s in steps] == ["follow", "sit", "getup", "follow", "follow", "sit"]
    assert [s.index for s in steps] == list(range(6))
    # after the get-up the character stands still before it walks
    assert not steps[3].seated and steps[3].seconds == S.STAND_SETTLE_S
    _, sm, _ = world
    chair = sm.objects["chair_1"].seat
    # The walk ends in front of the chair (it faces -x), on the facing side of its front edge.
    end = steps[0].leg.trajectory[-1]
    ahead = (end - chair.front_center) @ chair.facing
    assert 0.3 < ahead < 1.0 and abs((end - chair.front_center) @ np.array([-chair.facing[1], chair.facing[0]])) < 0.4
    # The second walk starts where the get-up is expected to leave the character.
    np.testing.assert_allclose(steps[4].plan_start, S.predicted_standing_spot(chair))
    assert steps[4].leg.trajectory.shape[1] == 2 and steps[4].timeout_s == pytest.approx(
        steps[4].leg.duration + S.FOLLOW_EXTRA_S)
    assert steps[1].timeout_s == S.SIT_TIMEOUT_S and steps[2].timeout_s == S.GETUP_TIMEOUT_S


def test_no_ops_get_up_while_standing_and_sitting_where_one_sits(world):
    steps = expand(world, {"do": "get_up"}, {"do": "sit", "object": "chair_1"}, {"do": "sit", "object": "chair_1"},
                   {"do": "get_up"})
    assert kinds(steps) == [("walk", 1, True), ("sit", 1, False), ("getup", 3, False), ("idle", 3, True)]
    assert steps[2].label == "get up from chair_1"


def test_walk_follow_and_idle(world):
    steps = expand(world, {"do": "walk_to", "position": [1.0, 1.5]}, {"do": "idle", "seconds": 2.0},
                   {"do": "follow", "path": [[3.0, -0.5], [3.5, 0.5], [3.0, 1.5]]},
                   {"do": "walk_to", "object": "crate"})
    assert kinds(steps) == [("walk", 0, False), ("idle", 1, False), ("walk", 2, True), ("follow", 2, False),
                            ("walk", 3, False)]
    np.testing.assert_allclose(steps[0].leg.trajectory[-1], [1.0, 1.5], atol=1e-9)
    assert steps[1].policy == "follow" and not steps[1].seated and steps[1].seconds == 2.0
    np.testing.assert_allclose(steps[3].leg.trajectory[-1], [3.0, 1.5], atol=1e-9)
    # timed at the walking speed: 0.1 s samples never further apart than speed * dt
    gaps = np.linalg.norm(np.diff(steps[3].leg.trajectory, axis=0), axis=1)
    assert gaps.max() <= S.WALK_SPEED * O.TRAJ_DT + 1e-6
    # walk_to a box: next to it, not into it
    _, sm, _ = world
    end = steps[4].leg.trajectory[-1]
    from simulation.scene_model import point_polygon_distance

    d = point_polygon_distance(end[None], sm.objects["crate"].footprint)[0]
    assert 0.2 < d < 0.5


def test_idle_while_seated_uses_the_sit_policy(world):
    steps = expand(world, {"do": "sit", "object": "sofa"}, {"do": "idle", "seconds": 1.5},
                   {"do": "walk_to", "position": [0.0, -1.0]})
    assert kinds(steps) == [("walk", 0, True), ("sit", 0, False), ("idle", 1, False), ("getup", 2, True),
                            ("idle", 2, True), ("walk", 2, False)]
    assert steps[2].seated and steps[2].policy == "sit" and steps[2].object_id == "sofa"
    assert S.required_policies(steps) == {"follow": 0, "sit": 0, "getup": 2}


@pytest.mark.parametrize("act,loc,words", [
    ({"do": "sit", "object": "nope"}, ["instruction", "actions", 0, "object"], "unknown object id"),
    ({"do": "sit", "object": "crate"}, ["instruction", "actions", 0, "object"], "is a box"),
    ({"do": "walk_to", "position": [1.5, -1.5]}, ["instruction", "actions", 0, "position"], "cannot plan"),
    ({"do": "walk_to", "object": "ghost"}, ["instruction", "actions", 0, "object"], "unknown object id"),
    ({"do": "follow", "path": [[0.0, -0.5], [1.5, -1.5]]}, ["instruction", "actions", 0, "path", 1],
     "inside an obstacle"),
])
def test_expansion_errors_name_the_action(world, act, loc, words):
    with pytest.raises(InputError) as e:
        expand(world, act)
    assert e.value.loc == loc and words in e.value.msg


# ---------------------------------------------------------------------------
# Transitions, driven with hand-made body states
# ---------------------------------------------------------------------------


def standing_bs(x: float, y: float, z: float | None = None, yaw: float = 0.0) -> O.BodyStates:
    bs = O.body_states(H.standing_qpos(x, y, yaw)[None], np.zeros((1, H.QVEL_SIZE)))
    if z is not None:
        bs.pos[:, :, 2] += z - bs.pos[0, 0, 2]
    return bs


def at(xyz) -> O.BodyStates:
    return standing_bs(xyz[0], xyz[1], xyz[2])


def run_until(sched, bs_fn, k0, k1):
    for k in range(k0, k1):
        sched.update(k, bs_fn(k))
        if sched.state is not S.JobState.RUNNING:
            return k
    return k1


def test_sit_settles_holds_and_hands_over_to_the_next_step(world):
    _, sm, planner = world
    steps = expand(world, {"do": "sit", "object": "chair_1"}, {"do": "get_up"})
    sched = S.Scheduler(steps[1:], sm, planner)  # start at the sit itself
    target = sm.objects["chair_1"].seat.sit_target
    far = target + np.array([0.5, 0.0, 0.3])
    sched.begin(0, at(far))
    run = sched.current
    assert run.phase is S.Phase.ACTIVE and sched.policy == "sit"
    np.testing.assert_allclose(run.target[0], target)
    sched.update(1, at(target + [0.05, 0, 0]))
    assert run.phase is S.Phase.SETTLING
    sched.update(2, at(far))  # left the threshold before the hold time
    assert run.phase is S.Phase.ACTIVE
    hold = sched.sit_settle_k  # a sit holds longer than the other steps (SIT_SETTLE_S)
    assert hold > sched.hold_k
    for k in range(3, 3 + hold):
        sched.update(k, at(target))
        assert run.phase is S.Phase.SETTLING and sched.index == 0
    sched.update(3 + hold, at(target))
    assert run.phase is S.Phase.DONE and run.succeeded
    assert sched.index == 1 and sched.current.phase is S.Phase.ACTIVE and sched.policy == "getup"
    assert [h[1] for h in run.history] == ["start", "enter", "leave", "enter", "hold"]
    # the get-up target was fixed from the feet when the step started
    feet_bs = at(target)
    expect = O.getup_target(feet_bs, sm.objects["chair_1"].seat.facing[None])
    np.testing.assert_allclose(sched.current.target, expect)
    assert sched.goal(feet_bs).shape == (1, O.OBJECT_GOAL_DIM)


def test_get_up_also_ends_standing_upright_near_its_target(world):
    """Off the 20 cm radius but standing (root at standing height, head above it)
    within GETUP_STOOD_RADIUS, held for the get-up's hold: the get-up is done.
    Crouched there, or standing farther off, it is not."""
    _, sm, planner = world
    steps = expand(world, {"do": "sit", "object": "chair_1"}, {"do": "get_up"})
    seat = sm.objects["chair_1"].seat

    def getup_from_seat():
        sched = S.Scheduler(steps[2:], sm, planner)  # the get-up itself
        sched.begin(0, at(seat.sit_target))
        assert sched.policy == "getup"
        return sched, sched.current.target[0]

    side = np.array([-seat.facing[1], seat.facing[0], 0.0])
    for offset, height, done in [(0.3, H.STAND_ROOT_HEIGHT - 0.04, True), (0.3, 0.72, False),
                                 (0.5, H.STAND_ROOT_HEIGHT - 0.04, False)]:
        sched, target = getup_from_seat()
        where = target + offset * side
        where[2] = height
        assert np.linalg.norm(where - target) > S.OBJECT_RADIUS
        for k in range(1, sched.getup_settle_k + 3):
            sched.update(k, at(where))
        assert (sched.index == 1) == done, (offset, height)
        assert sched.runs[0].succeeded == done


def test_timeout_fails_the_job_with_the_distance(world):
    _, sm, planner = world
    steps = expand(world, {"do": "sit", "object": "chair_1"})
    sched = S.Scheduler(steps[1:], sm, planner)
    far = sm.objects["chair_1"].seat.sit_target + np.array([1.0, 0.0, 0.3])
    sched.begin(0, at(far))
    n = int(round(S.SIT_TIMEOUT_S / H.CONTROL_DT))
    end = run_until(sched, lambda k: at(far), 1, n + 5)
    assert end == n and sched.state is S.JobState.FAILED
    assert sched.current.phase is S.Phase.TIMED_OUT
    assert "timed out after 10.0 s" in sched.failure and "sit on chair_1" in sched.failure


def test_fall_while_standing_uses_the_training_heights(world):
    _, sm, planner = world
    steps = expand(world, {"do": "idle", "seconds": 3.0})
    sched = S.Scheduler(steps, sm, planner)
    sched.begin(0, standing_bs(0, 0))
    sched.update(1, standing_bs(0, 0))
    assert sched.state is S.JobState.RUNNING
    low = standing_bs(0, 0)
    low.pos[0, HEAD, 2] = 0.85  # below training's 0.9 m head limit
    sched.update(2, low)
    assert sched.state is S.JobState.FAILED and sched.current.phase is S.Phase.FELL and sched.current.fell
    assert "fell" in sched.failure and "idle 3 s" in sched.failure


def test_seated_steps_fall_only_below_the_seated_head_height(world):
    _, sm, planner = world
    steps = expand(world, {"do": "sit", "object": "sofa"})
    sched = S.Scheduler(steps[1:], sm, planner)
    seat = sm.objects["sofa"].seat.sit_target
    bs = at(seat)
    bs.pos[0, HEAD, 2] = 0.8  # would be a fall when standing
    sched.begin(0, bs)
    sched.update(1, bs)
    assert sched.state is S.JobState.RUNNING
    bs.pos[0, HEAD, 2] = 0.5
    sched.update(2, bs)
    assert sched.state is S.JobState.FAILED
    # a torso/head floor contact is a fall anywhere
    sched2 = S.Scheduler(steps[1:], sm, planner)
    sched2.begin(0, at(seat))
    sched2.update(1, at(seat), fall_contact=True)
    assert sched2.state is S.JobState.FAILED and "floor" in sched2.failure


def test_idle_standing_holds_a_stationary_trajectory_and_ends_on_time(world):
    _, sm, planner = world
    steps = expand(world, {"do": "idle", "seconds": 1.0}, start=(0.3, -0.2))
    sched = S.Scheduler(steps, sm, planner)
    bs = standing_bs(0.3, -0.2)
    sched.begin(0, bs)
    g = sched.goal(bs)
    assert g.shape == (1, O.FOLLOW_GOAL_DIM)
    np.testing.assert_allclose(g, 0.0, atol=1e-12)  # all ten points where the root is
    end = run_until(sched, lambda k: bs, 1, 100)
    assert end == 30 and sched.state is S.JobState.SUCCEEDED and sched.runs[0].succeeded


def walk_sched(world, *acts, start=(0.0, 0.0)):
    _, sm, planner = world
    steps = expand(world, *acts, start=start)
    sched = S.Scheduler(steps, sm, planner)
    return sched, steps


def on_track(sched, lateral=0.0):
    def fn(k):
        run = sched.current
        x, y = S._traj_point(run.traj[0], (k - run.k_traj0) * H.CONTROL_DT)
        return standing_bs(x, y + lateral)
    return fn


def test_walk_on_track_succeeds_after_duration_and_hold(world):
    sched, steps = walk_sched(world, {"do": "walk_to", "position": [1.0, 1.5]})
    sched.begin(0, standing_bs(0, 0))
    end = run_until(sched, on_track(sched), 1, 1000)
    dur_k = math.ceil(steps[0].leg.duration / H.CONTROL_DT - 1e-9)
    assert sched.state is S.JobState.SUCCEEDED
    assert dur_k + sched.hold_k <= end <= dur_k + sched.hold_k + 1
    assert sched.replans == 0 and [p["kind"] for p in sched.paths] == ["planned"]
    m = sched.step_metrics()[0]
    assert m["success"] and m["final_root_target_distance_m"] < 1e-6


def test_a_walk_that_sets_off_behind_the_character_starts_with_a_side_step(world):
    """Facing +x with the goal behind: the walk first steps out at TURN_STEP_DEG to
    one side, then goes on to the same goal; facing the goal, the plan is kept."""
    sched, steps = walk_sched(world, {"do": "walk_to", "position": [-2.5, 0.3]})
    sched.begin(0, standing_bs(0, 0, yaw=0.0))
    assert [p["kind"] for p in sched.paths] == ["planned", "replanned"]
    assert sched.paths[-1]["reason"] == "turn at the start"
    traj = sched.current.traj[0]
    first = traj[np.argmax(np.linalg.norm(traj, axis=1) > 0.3)]
    assert abs(math.degrees(math.atan2(first[1], first[0]))) <= S.TURN_STEP_DEG + 10
    np.testing.assert_allclose(traj[-1], [-2.5, 0.3], atol=1e-6)
    assert sched.current.deadline_k >= int(sched.current.traj_duration / H.CONTROL_DT)
    facing, _ = walk_sched(world, {"do": "walk_to", "position": [-2.5, 0.3]})
    facing.begin(0, standing_bs(0, 0, yaw=math.pi))
    assert [p["kind"] for p in facing.paths] == ["planned"]


def test_off_track_triggers_a_replan_from_the_current_position(world):
    sched, steps = walk_sched(world, {"do": "walk_to", "position": [3.0, 0.0]})
    sched.begin(0, standing_bs(0, 0))
    run_until(sched, on_track(sched), 1, 20)
    assert sched.replans == 0
    pushed = on_track(sched, lateral=0.8)(20)
    sched.update(20, pushed)
    assert sched.replans == 1 and sched.current.phase is S.Phase.ACTIVE and sched.current.k_traj0 == 20
    new = sched.paths[-1]
    assert new["kind"] == "replanned" and "off the trajectory" in new["reason"]
    np.testing.assert_allclose(new["points"][0], pushed.pos[0, 0, :2], atol=0.06)  # from where it is
    np.testing.assert_allclose(new["points"][-1], [3.0, 0.0], atol=1e-6)  # to the same goal
    # no second replan within the minimum interval even when still off
    sched.update(21, standing_bs(5.0, 5.0))
    assert sched.replans == 1
    end = run_until(sched, on_track(sched), 22, 2000)
    assert sched.state is S.JobState.SUCCEEDED, sched.failure
    assert sched.step_metrics()[0]["replans"] == 1 and end > 20


def test_follow_path_through_a_box_is_replanned_around_it(world):
    _, sm, _ = world
    # straight through the crate at (1.5, -1.5)
    sched, steps = walk_sched(world, {"do": "follow", "path": [[0.0, -1.5], [3.0, -1.5]]}, start=(0.0, -1.5))
    assert [s.kind for s in steps] == ["follow"]
    sched.begin(0, standing_bs(0, -1.5))
    run_until(sched, on_track(sched), 1, 12)
    assert sched.replans >= 1
    p = sched.paths[-1]
    assert p["kind"] == "replanned" and p["reason"] == "path ahead blocked"
    assert sched._replan_leg is not None
    from simulation.scene_model import point_polygon_distance

    d = point_polygon_distance(p["trajectory"], sm.objects["crate"].footprint)
    assert d.min() > 0.15  # the new trajectory keeps off the box
    np.testing.assert_allclose(p["trajectory"][-1], [3.0, -1.5], atol=1e-6)
    end = run_until(sched, on_track(sched), 12, 2000)
    assert sched.state is S.JobState.SUCCEEDED, sched.failure


def test_walk_is_replanned_at_its_start_when_the_character_is_elsewhere(world):
    sched, steps = walk_sched(world, {"do": "walk_to", "position": [2.0, -0.3]})
    sched.begin(0, standing_bs(0.0, 0.8))  # expansion assumed (0, 0)
    run = sched.current
    assert run.start_replans == 1 and run.replans == 0
    np.testing.assert_allclose(run.traj[0, 0], [0.0, 0.8], atol=0.06)
    assert sched.paths[-1]["reason"] == "start"


def test_abort_and_invalid_transitions(world):
    sched, steps = walk_sched(world, {"do": "walk_to", "position": [1.0, 0.0]}, {"do": "idle", "seconds": 1.0})
    sched.begin(0, standing_bs(0, 0))
    with pytest.raises(S.TransitionError):
        sched.fire(sched.current, S.Trigger.HOLD)  # ACTIVE cannot hold without settling
    sched.abort("reached the simulated-time limit of 1 s", 5)
    assert sched.state is S.JobState.FAILED and sched.failure.startswith("reached the simulated-time limit")
    assert [r.phase for r in sched.runs] == [S.Phase.ABORTED, S.Phase.ABORTED]
    assert sched.runs[0].reason and sched.runs[1].reason is None
    am = sched.action_metrics(actions({"do": "walk_to", "position": [1.0, 0.0]}, {"do": "idle", "seconds": 1.0}))
    assert [a["status"] for a in am] == ["aborted", "aborted"] and not any(a["success"] for a in am)


def test_transition_table_is_closed():
    finals = set(S.FINAL_PHASES)
    for (src, _), dst in S.TRANSITIONS.items():
        assert src not in finals
        assert dst in S.Phase
    assert all((p, t) not in S.TRANSITIONS for p in finals for t in S.Trigger)


def test_follow_goal_is_the_observation_modules_for_every_step(world):
    sched, steps = walk_sched(world, {"do": "walk_to", "position": [1.5, 0.5]})
    sched.begin(0, standing_bs(0, 0))
    traj = sched.current.traj
    n_end = int(np.ceil((traj.shape[1] - 1) * O.TRAJ_DT / H.CONTROL_DT))
    for k in (0, 1, 7, n_end - 1, n_end, n_end + 40):
        sched.k = k
        bs = standing_bs(0.1 * k / 30, 0.02, yaw=0.3)
        want = O.follow_goal(bs, O.future_points(traj, np.array([k])))
        np.testing.assert_allclose(sched.goal(bs), want, atol=1e-12)
