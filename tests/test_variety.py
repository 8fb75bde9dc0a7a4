"""Seeded variety (issue 23): what a job's seed draws (worker.scheduler.JobVariety),
the planner's varied walks (planner.plan), options.speed / options.style at the
API, and training.variety's distance."""
from __future__ import annotations

import json
import re
from pathlib import Path
from typing import get_args

import numpy as np
import pytest

from planner.astar import polyline_free
from planner.plan import APPROACH_MAX_DEG, DEFAULT_MAX_DETOUR, STAND_DISTANCE_SPREAD, ScenePlanner
from services.schemas import WALK_SPEED_RANGE, Instruction, JobOptions, Scene, WalkStyle
from simulation import observations as O
from simulation.scene_model import build_scene_model
from worker import scheduler as S

REPO = Path(__file__).resolve().parents[1]

SCENE = {
    "character": {"position": [0.0, 0.0], "yaw_deg": 0.0},
    "objects": [
        {"id": "chair_1", "kind": "chair", "pose": {"position": [4.0, 1.0, 0.0], "yaw_deg": 180.0}},
        {"id": "sofa", "kind": "sofa", "pose": {"position": [-1.5, 3.5, 0.0], "yaw_deg": -90.0}},
        {"id": "crate", "kind": "box", "size": [0.8, 0.8, 0.5], "pose": {"position": [2.0, 0.3, 0.0]}},
    ],
    "bounds": {"min": [-4.0, -3.0], "max": [6.0, 5.0]},
}
ACTIONS = [{"do": "sit", "object": "chair_1"}, {"do": "get_up"}, {"do": "walk_to", "position": [1.0, 3.0]},
           {"do": "sit", "object": "sofa"}]


@pytest.fixture(scope="module")
def world():
    scene = Scene.model_validate(SCENE)
    return scene, build_scene_model(scene), S.ScenePathPlanner(scene)


def expand(world, variety: S.JobVariety, acts=ACTIONS) -> list[S.Step]:
    scene, sm, planner = world
    return S.expand_actions(Instruction.model_validate({"actions": acts}).actions, sm, planner.for_job(variety),
                            scene.character.position)


# ---------------------------------------------------------------------------
# What a seed draws
# ---------------------------------------------------------------------------


def test_styles_are_the_schema_s_and_stay_inside_what_the_policies_do():
    assert set(S.STYLES) == set(get_args(WalkStyle))
    for name, r in S.STYLES.items():
        assert WALK_SPEED_RANGE[0] <= r.speed.lo <= r.speed.reference <= r.speed.hi <= WALK_SPEED_RANGE[1], name
        assert S.STAND_SETTLE_S <= r.stand_s.lo <= r.stand_s.reference <= r.stand_s.hi, name
        assert 0.0 <= r.seated_pause_s.lo <= r.seated_pause_s.reference <= r.seated_pause_s.hi, name
    for v in np.linspace(*WALK_SPEED_RANGE, 11):
        assert S.ACCEL_RANGE[0] <= S.walk_accel(v) <= S.ACCEL_RANGE[1]
    assert S.walk_accel(S.WALK_SPEED) == pytest.approx(0.8)  # the planner's default: seed 0 is unchanged


def test_readme_states_the_style_ranges():
    text = (REPO / "README.md").read_text()
    d = S.STYLES["default"]
    assert (f"`default` ({d.speed.lo:g}-{d.speed.hi:g} m/s, seated pause {d.seated_pause_s.lo:g}-"
            f"{d.seated_pause_s.hi:g} s, stand {d.stand_s.lo:g}-{d.stand_s.hi:g} s)") in text
    for name in ("brisk", "relaxed"):
        r = S.STYLES[name]
        assert (f"`{name}` ({r.speed.lo:g}-{r.speed.hi:g}, {r.seated_pause_s.lo:g}-{r.seated_pause_s.hi:g}, "
                f"{r.stand_s.lo:g}-{r.stand_s.hi:g})") in text, name
    assert f"{WALK_SPEED_RANGE[0]:g}-{WALK_SPEED_RANGE[1]:g}" in text


def test_seed_zero_is_the_reference_character(world):
    v = S.JobVariety(0)
    assert (v.speed, v.accel, v.paths) == (S.WALK_SPEED, 0.8, None)
    _, _, planner = world
    assert planner.variety.describe() == S.JobVariety.reference().describe()
    steps = expand(world, v)
    plain = S.expand_actions(Instruction.model_validate({"actions": ACTIONS}).actions, world[1], planner,
                             world[0].character.position)
    assert [s.label for s in steps] == [s.label for s in plain]
    for a, b in zip(steps, plain):
        if a.leg is not None:
            np.testing.assert_array_equal(a.leg.trajectory, b.leg.trajectory)
            assert a.leg.via is None
    stands = [s for s in steps if s.kind == "idle"]
    assert [s.seconds for s in stands] == [S.STAND_SETTLE_S] and not stands[0].seated  # no seated pause


def test_the_same_seed_draws_the_same_and_others_differ_within_bounds(world):
    def drawn(seed):
        steps = expand(world, S.JobVariety(seed))
        return steps, [(s.kind, s.label, s.seconds, None if s.leg is None else s.leg.trajectory.tobytes())
                       for s in steps]

    assert drawn(5)[1] == drawn(5)[1]
    r = S.STYLES["default"]
    speeds, pauses, stands, durations, ends = set(), set(), set(), set(), set()
    for seed in range(1, 13):
        steps, _ = drawn(seed)
        walks = [s for s in steps if s.kind == "walk"]
        assert len({s.leg.speed for s in walks}) == 1
        speeds.add(walks[0].leg.speed)
        assert r.speed.lo <= walks[0].leg.speed <= r.speed.hi
        gaps = np.linalg.norm(np.diff(walks[0].leg.trajectory, axis=0), axis=1)
        assert gaps.max() <= walks[0].leg.speed * O.TRAJ_DT + 1e-6  # timed at the drawn speed
        seated = [s.seconds for s in steps if s.kind == "idle" and s.seated]
        standing = [s.seconds for s in steps if s.kind == "idle" and not s.seated]
        assert all(r.seated_pause_s.lo <= x <= r.seated_pause_s.hi for x in seated)
        assert len(standing) == 1 and r.stand_s.lo <= standing[0] <= r.stand_s.hi
        pauses.update(seated)
        stands.update(standing)
        durations.add(round(sum(s.leg.duration for s in walks), 3))
        ends.add(tuple(np.round(walks[0].leg.goal, 3)))
    assert len(speeds) == 12 and len(stands) >= 10 and len(pauses) >= 10 and len(durations) == 12  # 0.01 s steps
    assert len(ends) >= 10  # the standing spot in front of the chair moves with the seed
    assert max(speeds) - min(speeds) > 0.3


@pytest.mark.parametrize("first", [1, 17, 1000, 123457])
def test_any_sixteen_consecutive_seeds_cover_the_speed_span_evenly(first):
    span = S.STYLES["default"].speed
    speeds = sorted(S.JobVariety(seed).speed for seed in range(first, first + 16))
    gaps = np.diff([span.lo, *speeds, span.hi])
    # the largest gap of 16 consecutive seeds is 0.09 of the span for every start up to
    # 5000; 16 uniform draws leave one over a quarter in about one batch in six
    assert gaps.max() < 0.1 * (span.hi - span.lo), (first, speeds)
    assert len(set(speeds)) == 16


def test_options_speed_fixes_the_speed_and_style_narrows_the_draw(world):
    v = S.JobVariety.from_options(JobOptions(seed=3, speed=0.7))
    assert v.speed == 0.7 and v.accel == S.walk_accel(0.7)
    walk = next(s for s in expand(world, v) if s.kind == "walk")
    assert walk.leg.speed == 0.7
    for style in ("brisk", "relaxed"):
        r = S.STYLES[style]
        for seed in range(1, 6):
            assert r.speed.lo <= S.JobVariety.from_options(JobOptions(seed=seed, style=style)).speed <= r.speed.hi
    # without drawing, every seed is the style's reference character
    assert S.JobVariety(9, "relaxed", drawn=False).speed == S.STYLES["relaxed"].speed.reference


# ---------------------------------------------------------------------------
# The planner's varied walks
# ---------------------------------------------------------------------------


def test_varied_paths_stay_collision_free_and_near_shortest():
    sp = ScenePlanner(SCENE)
    grid = sp.grid()
    seat = sp.seat("chair_1")
    lines, varied = set(), 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        for goal, start in (({"object": "chair_1"}, (0.0, 0.0)), ([1.0, 3.0], (3.0, -1.0)), ([5.0, -2.0], (-3.0, 2.0))):
            r = sp.plan(goal, start, rng=rng)
            shortest = sp.plan(list(r.goal), start)
            assert polyline_free(grid, r.waypoints)
            assert r.length <= (1 + DEFAULT_MAX_DETOUR) * shortest.length + 1e-6
            varied += r.via is not None
            lines.add(np.round(r.waypoints, 2).tobytes())
            if r.goal_kind == "seat":  # the standing spot: round the facing, near the usual distance
                rel = np.subtract(r.goal, seat.center[:2])
                off = np.degrees(np.arctan2(rel[1], rel[0])) - seat.facing_yaw_deg
                assert abs((off + 180) % 360 - 180) <= APPROACH_MAX_DEG + 1e-6
                assert abs(np.linalg.norm(rel) - seat.front_offset - 0.55) <= STAND_DISTANCE_SPREAD + 1e-6
    assert varied >= 60 and len(lines) >= 100, (varied, len(lines))  # of 120 walks


def test_a_replan_keeps_the_line_through_its_via_point(world):
    _, _, planner = world
    job = planner.for_job(S.JobVariety(4))
    leg = job.to_point((-3.0, -2.0), (5.0, 3.0), varied=True)
    assert leg.via is not None
    again = job.to_point((-2.9, -2.1), leg.goal, via=leg.via)  # the character stood a little aside

    def miss(w):  # how far the walk passes from the via point
        return float(np.linalg.norm(w - leg.via, axis=1).min())

    assert again.via is not None and miss(again.waypoints) < 0.3
    straight = job.to_point((-2.9, -2.1), leg.goal)  # a replan off the trajectory
    assert straight.via is None and miss(straight.waypoints) > miss(again.waypoints) + 0.1


# ---------------------------------------------------------------------------
# Through the pipeline
# ---------------------------------------------------------------------------


FRAME_ARRAYS = ("time", "action_index", "step_index", "root_pos", "root_quat", "joints", "body_pos", "body_quat",
                "contacts")
WALL_CLOCK = ("wall_s", "cpu_s", "timings", "realtime_factor")  # the only run-to-run differences


def run(world, policies, seed: int):
    from simulation.clip import Clip
    from worker import pipeline as PL

    scene, sm, _ = world
    opts = JobOptions(seed=seed, formats=["npz"])
    planner = PL.scene_planner(scene, sm).for_job(S.JobVariety.from_options(opts))
    res = PL.run_job(scene, Instruction.model_validate({"actions": [{"do": "walk_to", "position": [1.6, 2.6]}]}),
                     opts, policies=policies, planner=planner)
    return Clip.from_npz_bytes(res.files["npz"]), res.metrics


def test_same_seed_same_clip_bytes_and_other_seeds_differ(world, follow_policies):
    (a, ma), (b, mb), (c, mc) = (run(world, follow_policies, s) for s in (7, 7, 8))
    assert ma["success"] and mb["success"] and mc["success"]
    for name in FRAME_ARRAYS:
        assert getattr(a, name).tobytes() == getattr(b, name).tobytes(), name
    assert a.steps == b.steps and a.meta == b.meta

    def paths(clip):
        return json.dumps([{**p, "points": p["points"].tolist(), "trajectory": p["trajectory"].tolist()}
                           for p in clip.paths])

    assert paths(a) == paths(b)
    assert {k: v for k, v in ma.items() if k not in WALL_CLOCK} == {k: v for k, v in mb.items() if k not in WALL_CLOCK}
    # another seed: another speed, another line, another clip
    assert a.steps[0]["speed_mps"] != c.steps[0]["speed_mps"] and a.steps[0]["via"] != c.steps[0]["via"]
    assert a.num_frames != c.num_frames or np.abs(a.body_pos - c.body_pos).max() > 0.05


def test_variety_skating_is_the_jobs_own_motion_figure(world, follow_policies):
    from training.variety import MAX_SKATING_RATIO, bars, motion_figures

    clip, metrics = run(world, follow_policies, 5)
    figs = motion_figures([clip])
    assert figs["all"] == metrics["motion"]  # one clip pooled: the job's metrics.json figure
    assert figs["walk"]["contact_pairs"] == figs["all"]["contact_pairs"]  # a walk-only job
    assert figs["sit"] is None and figs["getup"] is None
    assert figs["seated_idle"] is None and figs["standing_idle"] is None  # a pause on a seat and a standing one apart
    report = {"seeds": [5], "success": {"count": 1}, "overall": {"walk_speed_mps": None, "body_distance_m": None},
              "actions": [], "motion": figs}
    assert bars(report)["skating_ratio"] == (figs["all"]["skating_ratio"] <= MAX_SKATING_RATIO)
    report["motion"]["all"] = {**figs["all"], "skating_ratio": MAX_SKATING_RATIO + 0.01}
    assert bars(report)["skating_ratio"] is False


# ---------------------------------------------------------------------------
# The API
# ---------------------------------------------------------------------------


def job_body(**options) -> dict:
    return {"scene": {"objects": [{"id": "chair1", "kind": "chair", "pose": {"position": [2, 0, 0], "yaw_deg": 180}}],
                      "character": {"position": [0, 0]}},
            "instruction": {"actions": [{"do": "walk_to", "position": [1.0, 0.0]}]}, "options": options}


@pytest.mark.parametrize("options,loc,needle", [
    ({"speed": 2.0}, ["options", "speed"], "0.5-1.5 m/s"),
    ({"speed": 0.2}, ["options", "speed"], "0.5-1.5 m/s"),
    ({"speed": "fast"}, ["options", "speed"], "number"),
    ({"style": "sprint"}, ["options", "style"], "'brisk'"),
])
def test_bad_speed_or_style_is_a_422_naming_the_field(client, options, loc, needle):
    r = client.post("/v1/jobs", json=job_body(**options))
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert loc in [d["loc"] for d in detail], detail
    assert needle in next(d["msg"] for d in detail if d["loc"] == loc)


def test_speed_and_style_are_accepted_and_in_the_schema(client):
    r = client.post("/v1/jobs", json=job_body(seed=3, speed=1.2, style="brisk"))
    assert r.status_code == 202, r.text
    props = JobOptions.model_json_schema()["properties"]
    assert (props["speed"]["minimum"], props["speed"]["maximum"]) == WALK_SPEED_RANGE
    assert re.search(r"default.*brisk.*relaxed", json.dumps(props["style"]))


# ---------------------------------------------------------------------------
# training.variety's figure
# ---------------------------------------------------------------------------


def test_body_distance_aligns_in_time_before_it_measures():
    from training.variety import body_distance

    t = np.linspace(0.0, 1.0, 40)
    a = np.zeros((40, 15, 3))
    a[..., 0] = t[:, None]
    slow = np.zeros((80, 15, 3))
    slow[..., 0] = np.linspace(0.0, 1.0, 80)[:, None]  # the same motion at half the speed
    assert body_distance(a, a) == 0.0
    assert body_distance(a, slow) < 0.01
    assert body_distance(a, a + [0.0, 0.05, 0.0]) == pytest.approx(0.05)


def test_step_skating_windows_count_every_contact_pair_of_a_step_once(world, follow_policies):
    """training.analysis.step_skating: the time windows of a step split its contact
    pairs without loss or overlap, so they add up to the step kind's figure."""
    from training.analysis.step_skating import step_windows
    from training.variety import motion_figures

    clip, _ = run(world, follow_policies, 5)
    table = step_windows([clip])
    assert set(table) == {"walk"}
    assert sum(f["contact_pairs"] for _, f in table["walk"]) == motion_figures([clip])["walk"]["contact_pairs"]
    assert table["walk"][0][0] == "0.00-0.27 s" and table["walk"][-1][0].endswith("end")
