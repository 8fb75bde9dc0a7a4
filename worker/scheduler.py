"""The rule-based scheduler: the user's actions expanded into controller steps, and
a small finite-state machine that runs them one after the other.

Expansion (`expand_actions`) tracks where the character will be (standing at a
point, or seated on an object) and inserts what the user left out:

- `sit X [seat n]`: get up first if seated elsewhere, walk (A* via the planner) to
  the standing spot in front of the seat, then sit (sit policy, root target 5 cm
  above the seat-top centre). The seat is X's seat n (a sofa's cushions, numbered
  from the sitter's left) or, without n, X's seat nearest the character; the sit
  and get-up policies see a seat of several as the middle of the object moved onto
  it (simulation.observations.place_goal_frame). Sitting on the seat one already
  sits on is a no-op.
- `get_up`: the get-up policy towards simulation.observations.getup_target (fixed
  when the step starts: standing root height just ahead of the feet along the
  seat's facing); a no-op when standing. Every get-up is preceded by the job's
  seated pause (when it has one) and followed by its stand (at least
  STAND_SETTLE_S) before what comes next.
- `walk_to object`: get up if seated; walk to the object's standing spot (seats) or
  the nearest reachable free point beside it. `walk_to position`: walk there.
- `follow path`: get up if seated; walk to the path's start if it is more than
  0.5 m away; then the path itself, resampled to a timed trajectory at walking
  speed by the planner's trajectory function.
- `idle s`: the follow policy on a stationary trajectory (all points at the
  current position), or the sit policy on its seat target when seated.

Every walk is planned at expansion time from the predicted start, so planning
failures surface as InputError at the action before any simulation; a walk is
planned again at its start if the character is not where expansion predicted, and
one that sets off more than 80 degrees from the character's heading starts with a
side step (TURN_START_DEG).

Variety (issue 23): the planner carries the job's `JobVariety`, the choices its seed
makes (see there): the walking speed and acceleration of every walk and follow,
the line of each planned walk and its standing spot at a seat (planner.plan,
drawn at expansion; a replan at a walk's start keeps the line through the same
via point, one off the trajectory takes the shortest), and the pauses expansion
inserts. Seed 0 is the style's reference character: the service before issue 23.

Running (`Scheduler`): each step has a `Phase`; `update(k, bs)` is called once per
control step with the character's body states and fires the triggers of the
explicit `TRANSITIONS` table:

    PENDING  --start-->    ACTIVE
    ACTIVE   --enter-->    SETTLING    (inside the target threshold)
    SETTLING --leave-->    ACTIVE
    SETTLING --hold-->     DONE        (stayed inside for HOLD_S)  -> next step
    ACTIVE   --replan-->   ACTIVE      (walks: off the trajectory, or path ahead blocked)
    ACTIVE | SETTLING --timeout--> TIMED_OUT -> job failed
    ACTIVE | SETTLING --fall-->    FELL      -> job failed
    any unfinished   --abort-->    ABORTED   (time limit, NaN, cancel)

Thresholds: sit / get-up end when the root stays within 0.2 m of the target for
1.0 s / 0.5 s (timeouts 10 s / 6 s); walks and follows when, after the trajectory's time has
elapsed, the root stays within 0.3 m of its end point for 0.5 s (timeout: duration
+ 5 s); idles end after their seconds. Falls: while standing, training's test (head
below 0.9 m or pelvis below 0.5 m); while sitting or getting up, head below 0.6 m;
always, the pelvis, torso or head touching the floor.

Goal features come from simulation.observations only: follow ->
follow_goal(bs, future_points(traj, steps since the trajectory started)); sit /
get-up / seated idle -> object_goal(bs, object, bbox corners, target).
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from enum import Enum
from typing import Any, Protocol, Sequence

import numpy as np

from simulation import humanoid as H
from simulation import observations as O
from services.errors import InputError
from simulation.humanoid import fallen_standing_heights  # the fall rule training uses too

# --- tunables ------------------------------------------------------------------
WALK_SPEED = 1.0  # m/s, the planner's default: the reference character's
OBJECT_RADIUS = 0.2  # sit / get-up: root within this of the target
FOLLOW_END_RADIUS = 0.3  # walks: root within this of the end point
HOLD_S = 0.5  # ... for this long
# A sit hands over to what follows only after the root has held inside the radius
# this long: the get-up policy learnt from seated states settled so long
# (training.seated_poses), and started 0.5 s after the root entered it met a body
# still sinking onto a sofa and did not stand up in 6 s (examples/living_room).
SIT_SETTLE_S = 1.0
# A get-up hands over to the walker after the root has held inside the radius this
# long (training.analysis.handover_eval measures the walk that follows).
GETUP_SETTLE_S = 0.5
# A get-up also ends when the character stands upright (root within GETUP_STOOD_DZ of
# standing height, head GETUP_STOOD_HEAD above it) within GETUP_STOOD_RADIUS of the
# target, held as long: on stools the policy often stood 0.20-0.26 m short of its
# target, timed out, or sat back down and fell (handover_eval, seed 11).
GETUP_STOOD_RADIUS = 0.4
GETUP_STOOD_DZ = 0.07
GETUP_STOOD_HEAD = 0.4
SIT_TIMEOUT_S = 10.0
GETUP_TIMEOUT_S = 6.0
# After a get-up the character stands this long under the follow policy, target
# fixed, before anything else: the follow policy took over a body just stood up
# badly (training.analysis.handover_eval, seed 11, 150 trials of sit -> get up -> walk away:
# 0.71 of the chains succeeded with no stand, 0.81 / 0.91 / 0.93 with 0.5 / 1.0 / 1.5 s).
STAND_SETTLE_S = 1.0
FOLLOW_EXTRA_S = 5.0  # walk timeout = trajectory duration + this
REPLAN_DEVIATION = 0.5  # m from where the trajectory says the root should be
REPLAN_MIN_INTERVAL_S = 1.0
MAX_REPLANS_PER_STEP = 8
BLOCK_CHECK_EVERY = 10  # control steps between checks of the path ahead
BLOCK_LOOKAHEAD_S = 1.5
# A walk whose path sets off more than TURN_START_DEG from the way the character
# faces first steps TURN_STEP_M out at TURN_STEP_DEG to that side, then goes on
# along a path planned from there: the follow policy was trained on paths that
# start along the character's heading. training.analysis.handover_eval (seed 11, 150 chains
# of sit, get up, walk away) without the side step: the walk to the seat from
# standing fell on 29 of the 49 paths that set off 120-180 degrees from the heading,
# on 1 of 101 within 120; the walk away after the get-up and stand fell on 3 of 9 at
# 90-120 degrees. With it the chains succeed 0.913 (threshold 100), 0.933 (80).
TURN_START_DEG = 80.0
TURN_STEP_DEG = 75.0
TURN_STEP_M = 0.6
START_REPLAN_DISTANCE = 0.3  # replan a walk at its start when the root is this far from the planned start
FOLLOW_JOIN_DISTANCE = 0.5  # walk to a follow path's first point when farther than this
MIN_WALK = 0.05  # a walk shorter than this is skipped
GETUP_FORWARD = O.GETUP_STEP_FORWARD  # simulation.observations.getup_target's step ahead of the feet
SEATED_HEAD_MIN = 0.6
PREDICTED_FEET_AHEAD = 0.15  # expansion: seated feet this far ahead of the seat's front edge
HEAD = H.BODY_NAMES.index("head")
DT = H.CONTROL_DT

POLICY_OF_KIND = {"walk": "follow", "follow": "follow", "idle": "follow", "sit": "sit", "getup": "getup"}


# ---------------------------------------------------------------------------
# The planner, as the scheduler uses it
# ---------------------------------------------------------------------------


@dataclass
class Leg:
    """A planned walk: waypoints (M, 2), the timed trajectory (K, 2) at TRAJ_DT and
    the time it reaches its end; `via`, the point a varied walk bows out through
    (None: the shortest path), and the walking speed it was timed at."""

    waypoints: np.ndarray
    trajectory: np.ndarray
    duration: float
    goal: np.ndarray  # (2,)
    via: np.ndarray | None = None
    speed: float = WALK_SPEED


# ---------------------------------------------------------------------------
# Variety: the choices a job's seed makes (issue 23)
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Span:
    """A range a seed draws uniformly from, and the reference character's value."""

    lo: float
    hi: float
    reference: float

    def draw(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(self.lo, self.hi))

    def at(self, u: float) -> float:
        """The value at quantile `u` in [0, 1) of the span."""
        return float(self.lo + (self.hi - self.lo) * u)


# Seed n's walking speed sits at quantile frac(n / golden ratio) of its style's span
# (a Weyl sequence): any 16 consecutive seeds leave no gap over 0.09 of the span,
# where 16 uniform draws leave one over a quarter in about one batch in six.
SPEED_QUANTILE_STEP = (math.sqrt(5.0) - 1.0) / 2.0


def speed_quantile(seed: int) -> float:
    return float((int(seed) * SPEED_QUANTILE_STEP) % 1.0)


@dataclass(frozen=True)
class StyleRanges:
    """What one `options.style` draws from."""

    speed: Span  # m/s of every planned walk and follow (within services.schemas.WALK_SPEED_RANGE)
    stand_s: Span  # the stand after each get-up (at least STAND_SETTLE_S: see there)
    seated_pause_s: Span  # seated, before each get-up (0: none)


# The speeds stay inside the range the follow policy tracks (WALK_SPEED_RANGE); the
# stands never go below STAND_SETTLE_S, which the get-up -> walk hand-over needs.
STYLES: dict[str, StyleRanges] = {
    "default": StyleRanges(speed=Span(0.6, 1.4, WALK_SPEED), stand_s=Span(STAND_SETTLE_S, 1.6, STAND_SETTLE_S),
                           seated_pause_s=Span(0.0, 2.0, 0.0)),
    "brisk": StyleRanges(speed=Span(1.15, 1.5, 1.3), stand_s=Span(STAND_SETTLE_S, 1.2, STAND_SETTLE_S),
                         seated_pause_s=Span(0.0, 0.5, 0.0)),
    "relaxed": StyleRanges(speed=Span(0.5, 0.8, 0.65), stand_s=Span(1.3, 2.0, 1.5),
                           seated_pause_s=Span(1.0, 3.0, 2.0)),
}
# A walk's acceleration rises with its speed (a brisk walker also starts and stops
# sooner): the planner's 0.8 m/s^2 at 1 m/s, within what the follow policy was
# trained on (training.tasks.follow.TrajectoryStyle.accel: 1.0 m/s^2).
ACCEL_PER_SPEED = 0.8  # 1/s
ACCEL_RANGE = (0.5, 1.0)  # m/s^2


def walk_accel(speed: float) -> float:
    """The acceleration (m/s^2) of walks at `speed` (see ACCEL_PER_SPEED)."""
    return float(min(max(ACCEL_PER_SPEED * speed, ACCEL_RANGE[0]), ACCEL_RANGE[1]))


class JobVariety:
    """The choices one job's seed makes: who walks, how and along which line.

    One numpy SeedSequence per job, `SeedSequence(seed)`, spawns three streams
    (numpy Generators), each drawn in a fixed order, so a draw added to one leaves
    the others as they were:

    - the walking speed, once per job, from the style's speed span at the seed's
      quantile (`speed_quantile`: even over consecutive seeds), unless `speed` is
      given (options.speed); the acceleration follows from the speed
      (`walk_accel`). (Spawn key 0, the `walk` stream, is kept unused so the other
      streams keep their draws.)
    - `pauses` (1): per get-up, in expansion order, a seated pause before it
      (`seated_pause_seconds`) and the stand after it (`stand_seconds`).
    - `paths` (2): per planned walk, in expansion order, its standing spot when it
      goes to a seat and its via point (planner.plan.ScenePlanner.plan); replans
      draw nothing.

    The initial joint noise (worker.pipeline, INIT_NOISE_RAD) is drawn from
    `default_rng(seed)` itself, apart from these. With `drawn` False (default:
    seed 0) every choice is the style's reference value, the shortest path and
    the standing spot straight in front of a seat: seed 0 with the default style
    is the service before issue 23."""

    def __init__(self, seed: int = 0, style: str = "default", speed: float | None = None, *,
                 drawn: bool | None = None):
        if style not in STYLES:
            raise ValueError(f"unknown style {style!r} (one of {', '.join(STYLES)})")
        self.seed, self.style, self.ranges = int(seed), style, STYLES[style]
        self.drawn = self.seed != 0 if drawn is None else bool(drawn)
        _, self._pauses, paths = (np.random.default_rng(s) for s in np.random.SeedSequence(self.seed).spawn(3))
        self.paths: np.random.Generator | None = paths if self.drawn else None
        if speed is not None:
            self.speed = float(speed)
        elif self.drawn:
            self.speed = round(self.ranges.speed.at(speed_quantile(self.seed)), 3)
        else:
            self.speed = self.ranges.speed.reference
        self.accel = walk_accel(self.speed)

    @classmethod
    def from_options(cls, options: Any) -> "JobVariety":
        """The variety of a job with these services.schemas.JobOptions."""
        return cls(options.seed, options.style, options.speed)

    @classmethod
    def reference(cls, style: str = "default", speed: float | None = None) -> "JobVariety":
        return cls(0, style, speed, drawn=False)

    def _pause(self, span: Span) -> float:
        value = round(span.draw(self._pauses), 2)  # drawn either way: later pauses keep their draws
        return value if self.drawn else span.reference

    def seated_pause_seconds(self) -> float:
        """The next seated pause before a get-up (0: none)."""
        return self._pause(self.ranges.seated_pause_s)

    def stand_seconds(self) -> float:
        """The next stand after a get-up."""
        return self._pause(self.ranges.stand_s)

    def describe(self) -> dict:
        return {"seed": self.seed, "style": self.style, "drawn": self.drawn, "speed_mps": self.speed,
                "accel_mps2": round(self.accel, 4)}


# ---------------------------------------------------------------------------
# The planner, as the scheduler uses it
# ---------------------------------------------------------------------------


class PathPlanner(Protocol):
    variety: JobVariety  # the job's choices: its walks' speed and lines, the pauses expansion inserts

    def to_point(self, start: Sequence[float], goal: Sequence[float], *, via: Sequence[float] | None = None,
                 varied: bool = False) -> Leg: ...

    def to_object(self, start: Sequence[float], object_id: str, *, varied: bool = False,
                  seat: int | None = None) -> Leg: ...

    def along(self, waypoints: np.ndarray) -> Leg: ...

    def path_free(self, points: np.ndarray) -> bool: ...


class ScenePathPlanner:
    """The project's planner for one job (planner.plan.ScenePlanner: the grid is
    built once per scene and shared by every leg and replan, and by the jobs that
    `for_job` gives a planner of their own); trajectories from
    planner.trajectory.timed_trajectory at TRAJ_DT, at the job's speed and
    acceleration. `varied` walks (expansion's) draw their line and standing spot
    from the job's path stream; a replan goes through a given `via` point when
    that is still near the shortest way, else the shortest way."""

    def __init__(self, scene: Any, variety: JobVariety | None = None):
        import threading

        from planner.plan import PlanOptions, ScenePlanner

        self.variety = variety if variety is not None else JobVariety.reference()
        self._sp = ScenePlanner(scene, PlanOptions(dt=O.TRAJ_DT))
        self._lock = threading.RLock()  # the grid may be rebuilt larger by a plan

    def for_job(self, variety: JobVariety) -> "ScenePathPlanner":
        """This planner (its grid and lock shared) for a job with `variety`."""
        job = copy.copy(self)
        job.variety = variety
        return job

    def _leg(self, res) -> Leg:
        # the scene planner times at its default speed; the job's is applied here
        leg = self.along(res.waypoints)
        leg.goal = np.asarray(res.goal, float)
        leg.via = None if res.via is None else np.asarray(res.via, float)
        return leg

    def _rng(self, varied: bool) -> np.random.Generator | None:
        return self.variety.paths if varied else None

    def to_point(self, start, goal, *, via=None, varied: bool = False) -> Leg:
        with self._lock:
            return self._leg(self._sp.plan([float(goal[0]), float(goal[1])], [float(start[0]), float(start[1])],
                                           rng=self._rng(varied), via=via))

    def to_object(self, start, object_id: str, *, varied: bool = False, seat: int | None = None) -> Leg:
        with self._lock:
            return self._leg(self._sp.plan({"object": object_id, "seat": seat}, [float(start[0]), float(start[1])],
                                           rng=self._rng(varied)))

    def along(self, waypoints: np.ndarray) -> Leg:
        from planner.trajectory import timed_trajectory

        w = np.asarray(waypoints, float).reshape(-1, 2)
        v = self.variety
        tr = timed_trajectory(w, v.speed, v.accel, O.TRAJ_DT)
        return Leg(w, _two_points(tr.positions), float(tr.duration), w[-1].copy(), speed=v.speed)

    def path_free(self, points: np.ndarray) -> bool:
        from planner.astar import polyline_free

        with self._lock:
            grid = self._sp.grid()
        pts = np.asarray(points, float).reshape(-1, 2)
        if not grid.contains_all(pts):
            return True  # outside the planned area: nothing known there
        if len(pts) == 1:
            return bool(grid.is_free(pts[0]))
        return bool(polyline_free(grid, pts))


def _two_points(traj: np.ndarray) -> np.ndarray:
    t = np.asarray(traj, float).reshape(-1, 2)
    return np.concatenate([t, t[-1:]]) if len(t) < 2 else t


def planning_error_types() -> tuple[type, ...]:
    try:
        from planner.errors import PlanningError

        return (PlanningError,)
    except Exception:  # pragma: no cover
        return ()


# ---------------------------------------------------------------------------
# Steps and their expansion
# ---------------------------------------------------------------------------


@dataclass
class Step:
    index: int
    kind: str  # walk | follow | sit | getup | idle
    action_index: int  # the user's action it serves
    label: str
    inserted: bool = False  # added by the scheduler, not asked for directly
    object_id: str | None = None
    seat: int | None = None  # sit / get-up / seated idle / walk to a seat: the object's seat number
    leg: Leg | None = None  # walk / follow: the trajectory planned at expansion
    plan_start: np.ndarray | None = None  # where expansion expected the step to start
    seconds: float = 0.0  # idle duration
    seated: bool = False  # idle on a seat
    timeout_s: float = 0.0
    loc: list = field(default_factory=list)

    @property
    def policy(self) -> str:
        return "sit" if (self.kind == "idle" and self.seated) else POLICY_OF_KIND[self.kind]

    def to_dict(self) -> dict:
        return {"index": self.index, "kind": self.kind, "policy": self.policy, "action_index": self.action_index,
                "label": self.label, "inserted": self.inserted, "object": self.object_id, "seat": self.seat,
                "timeout_s": round(self.timeout_s, 3),
                "planned_duration_s": None if self.leg is None else round(self.leg.duration, 3),
                "speed_mps": None if self.leg is None else self.leg.speed,
                "via": None if self.leg is None or self.leg.via is None else [round(float(c), 4) for c in self.leg.via],
                "seconds": self.seconds if self.kind == "idle" else None}


def describe_action(act: Any) -> str:
    do = act.do
    if do == "sit":
        return f"sit on {act.object}" + ("" if getattr(act, "seat", None) is None else f" seat {act.seat}")
    if do == "get_up":
        return "get up"
    if do == "walk_to":
        return f"walk to {act.object}" if act.object is not None else \
            f"walk to ({act.position[0]:.2f}, {act.position[1]:.2f})"
    if do == "follow":
        return f"follow a path of {len(act.path)} points"
    if do == "idle":
        return f"idle {act.seconds:g} s"
    return str(do)


def _fmt(p: Sequence[float]) -> str:
    return f"({p[0]:.2f}, {p[1]:.2f})"


def nearest_seat(oi, xy: np.ndarray) -> int | None:
    """The number of the object's seat nearest `xy` (seat-top centres on the floor
    plan); None for an object with one seat. The character is the scene's only
    sitter, so every seat is free."""
    if len(oi.seats) <= 1:
        return None
    return int(np.argmin([math.hypot(seat.center[0] - xy[0], seat.center[1] - xy[1]) for seat in oi.seats]))


def step_seat(oi, seat: int | None):
    """The SeatRecord a step uses: seat number `seat` of the object, else its whole seat."""
    return oi.seat if seat is None else oi.seats[seat]


def seat_label(object_id: str, seat: int | None) -> str:
    return object_id if seat is None else f"{object_id} seat {seat}"


def stood_up(bs: O.BodyStates, target: np.ndarray) -> bool:
    """Standing upright near the get-up target (see GETUP_STOOD_RADIUS)."""
    root = bs.pos[0, 0]
    return (math.hypot(root[0] - target[0], root[1] - target[1]) < GETUP_STOOD_RADIUS
            and abs(root[2] - H.STAND_ROOT_HEIGHT) < GETUP_STOOD_DZ
            and bs.pos[0, HEAD, 2] - root[2] > GETUP_STOOD_HEAD)


def predicted_standing_spot(seat) -> np.ndarray:
    """Where expansion expects the character after getting up from `seat` (a
    SeatRecord): the get-up target for feet just ahead of the seat's front edge."""
    f = seat.facing
    feet = seat.front_center + f * PREDICTED_FEET_AHEAD
    return feet + f * GETUP_FORWARD


def expand_actions(actions: Sequence[Any], scene_model, planner: PathPlanner, start_xy: Sequence[float], *,
                   loc_prefix: Sequence = ("instruction",), follow_join: float = FOLLOW_JOIN_DISTANCE
                   ) -> list[Step]:
    """The controller steps for the user's actions (see the module docstring).

    Raises InputError with loc [*loc_prefix, "actions", j, ...] when an action
    cannot be carried out in this scene (unknown object, no seat, no path)."""
    plan_errors = planning_error_types()
    variety = planner.variety
    steps: list[Step] = []
    pos = np.asarray(start_xy, float)[:2].copy()
    seated_on: str | None = None  # the object the character sits on after the steps so far
    seated_seat: int | None = None  # and its seat number there

    def add(kind: str, j: int, label: str, **kw) -> Step:
        s = Step(index=len(steps), kind=kind, action_index=j, label=label, **kw)
        steps.append(s)
        return s

    def info(j: int, object_id: str):
        oi = scene_model.objects.get(object_id)
        if oi is None:
            known = ", ".join(repr(k) for k in list(scene_model.objects)[:10]) or "none"
            raise InputError(list(loc_prefix) + ["actions", j, "object"],
                             f"unknown object id {object_id!r} (scene objects: {known})")
        return oi

    def seat_of(j: int, object_id: str, place: int | None) -> int | None:
        """The seat number a sit on `object_id` uses: `place` when given, else the
        seat nearest the character (None: the object has one seat)."""
        oi = info(j, object_id)
        loc = list(loc_prefix) + ["actions", j, "object"]
        if not oi.seatable:
            raise InputError(loc, f"object {object_id!r} is a {oi.kind}; sit needs a chair, stool, sofa or mesh")
        try:
            oi.require_seat(loc)
        except InputError as exc:
            raise InputError(loc, f"object {object_id!r} has no usable seat: {exc.msg}") from None
        if place is None:
            return nearest_seat(oi, pos)
        oi.require_seat(list(loc_prefix) + ["actions", j, "seat"], place)
        return place if len(oi.seats) > 1 else None

    def plan(j: int, what: str, fn, *args, loc_tail: Sequence = ()) -> Leg:
        try:
            return fn(*args, varied=True)  # the job's line (replans keep or straighten it)
        except plan_errors as exc:
            raise InputError(list(loc_prefix) + ["actions", j] + list(loc_tail),
                             f"cannot plan the walk {what}: {exc.msg}") from None
        except InputError as exc:
            raise InputError(list(loc_prefix) + ["actions", j] + list(loc_tail),
                             f"cannot plan the walk {what}: {exc.msg}") from None

    def walk(j: int, leg: Leg, label: str, inserted: bool, object_id: str | None = None) -> None:
        nonlocal pos
        if np.linalg.norm(leg.goal - pos) >= MIN_WALK or len(leg.waypoints) > 2:
            add("walk", j, label, inserted=inserted, object_id=object_id, leg=leg, plan_start=pos.copy(),
                timeout_s=leg.duration + FOLLOW_EXTRA_S, loc=list(loc_prefix) + ["actions", j])
        pos = leg.goal.copy()

    def stand_up(j: int) -> Step | None:
        nonlocal pos, seated_on, seated_seat
        if seated_on is None:
            return None
        seat = step_seat(scene_model.objects[seated_on], seated_seat)
        where = seat_label(seated_on, seated_seat)
        loc = list(loc_prefix) + ["actions", j]
        pause, stand = variety.seated_pause_seconds(), variety.stand_seconds()
        if pause >= DT:
            add("idle", j, f"pause {pause:g} s on {where}", inserted=True, object_id=seated_on, seat=seated_seat,
                seconds=pause, seated=True, timeout_s=pause, loc=loc)
        getup = add("getup", j, f"get up from {where}", inserted=True, object_id=seated_on, seat=seated_seat,
                    timeout_s=GETUP_TIMEOUT_S, loc=loc)
        pos = predicted_standing_spot(seat)
        add("idle", j, f"stand {stand:g} s", inserted=True, seconds=stand, plan_start=pos.copy(), timeout_s=stand,
            loc=loc)
        seated_on = seated_seat = None
        return getup

    for j, act in enumerate(actions):
        do = act.do
        loc = list(loc_prefix) + ["actions", j]
        if do == "sit":
            if seated_on == act.object and (act.seat is None or act.seat == (seated_seat or 0)):
                continue  # already there
            stand_up(j)
            place = seat_of(j, act.object, act.seat)
            where = seat_label(act.object, place)
            leg = plan(j, f"to {where}", lambda *a, **kw: planner.to_object(*a, seat=place, **kw), pos, act.object,
                       loc_tail=["object"] if act.seat is None else ["seat"])
            walk(j, leg, f"walk to {where}", True, act.object)
            add("sit", j, f"sit on {where}", object_id=act.object, seat=place, timeout_s=SIT_TIMEOUT_S, loc=loc)
            seated_on, seated_seat = act.object, place
        elif do == "get_up":
            if seated_on is None:
                continue
            getup = stand_up(j)
            getup.inserted = False  # the user's own action
        elif do == "walk_to":
            stand_up(j)
            if act.object is not None:
                info(j, act.object)
                leg = plan(j, f"to {act.object}", planner.to_object, pos, act.object, loc_tail=["object"])
                walk(j, leg, f"walk to {act.object}", False, act.object)
            else:
                goal = np.asarray(act.position, float)
                leg = plan(j, f"to {_fmt(goal)}", planner.to_point, pos, goal, loc_tail=["position"])
                walk(j, leg, f"walk to {_fmt(goal)}", False)
        elif do == "follow":
            stand_up(j)
            path = np.asarray(act.path, float).reshape(-1, 2)
            if np.linalg.norm(path[0] - pos) > follow_join:
                leg = plan(j, f"to the path's start {_fmt(path[0])}", planner.to_point, pos, path[0],
                           loc_tail=["path", 0])
                walk(j, leg, f"walk to the path's start {_fmt(path[0])}", True)
            if not planner.path_free(path[-1:]):
                raise InputError(loc + ["path", len(path) - 1],
                                 f"the path ends at {_fmt(path[-1])}, inside an obstacle (or within the body "
                                 f"radius of one)")
            try:
                leg = planner.along(np.concatenate([pos[None], path]) if np.linalg.norm(path[0] - pos) > 1e-6
                                    else path)
            except ValueError as exc:
                raise InputError(loc + ["path"], f"cannot time the path: {exc}") from None
            add("follow", j, f"follow the path ({len(path)} points)", leg=leg, plan_start=pos.copy(),
                timeout_s=leg.duration + FOLLOW_EXTRA_S, loc=loc)
            pos = leg.goal.copy()
        elif do == "idle":
            if seated_on is not None:
                add("idle", j, f"idle {act.seconds:g} s on {seat_label(seated_on, seated_seat)}", object_id=seated_on,
                    seat=seated_seat, seconds=float(act.seconds),
                    seated=True, timeout_s=float(act.seconds), loc=loc)
            else:
                add("idle", j, f"idle {act.seconds:g} s", seconds=float(act.seconds), plan_start=pos.copy(),
                    timeout_s=float(act.seconds), loc=loc)
        else:  # the schema forbids it
            raise InputError(loc + ["do"], f"unknown action {do!r}")
    return steps


def required_policies(steps: Sequence[Step]) -> dict[str, int]:
    """Policy name -> the first user action index that needs it."""
    out: dict[str, int] = {}
    for s in steps:
        out.setdefault(s.policy, s.action_index)
    return out


# ---------------------------------------------------------------------------
# The state machine
# ---------------------------------------------------------------------------


class Phase(str, Enum):
    PENDING = "pending"
    ACTIVE = "active"
    SETTLING = "settling"
    DONE = "done"
    TIMED_OUT = "timed_out"
    FELL = "fell"
    ABORTED = "aborted"


class Trigger(str, Enum):
    START = "start"
    ENTER = "enter"
    LEAVE = "leave"
    HOLD = "hold"
    REPLAN = "replan"
    TIMEOUT = "timeout"
    FALL = "fall"
    ABORT = "abort"


TRANSITIONS: dict[tuple[Phase, Trigger], Phase] = {
    (Phase.PENDING, Trigger.START): Phase.ACTIVE,
    (Phase.ACTIVE, Trigger.ENTER): Phase.SETTLING,
    (Phase.SETTLING, Trigger.LEAVE): Phase.ACTIVE,
    (Phase.SETTLING, Trigger.HOLD): Phase.DONE,
    (Phase.ACTIVE, Trigger.REPLAN): Phase.ACTIVE,
    (Phase.ACTIVE, Trigger.TIMEOUT): Phase.TIMED_OUT,
    (Phase.SETTLING, Trigger.TIMEOUT): Phase.TIMED_OUT,
    (Phase.ACTIVE, Trigger.FALL): Phase.FELL,
    (Phase.SETTLING, Trigger.FALL): Phase.FELL,
    (Phase.PENDING, Trigger.ABORT): Phase.ABORTED,
    (Phase.ACTIVE, Trigger.ABORT): Phase.ABORTED,
    (Phase.SETTLING, Trigger.ABORT): Phase.ABORTED,
}
FINAL_PHASES = (Phase.DONE, Phase.TIMED_OUT, Phase.FELL, Phase.ABORTED)


class JobState(str, Enum):
    READY = "ready"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


class TransitionError(RuntimeError):
    pass


@dataclass
class StepRun:
    """The runtime record of one step."""

    step: Step
    phase: Phase = Phase.PENDING
    k_start: int = -1
    k_end: int = -1
    k_traj0: int = -1  # control step at which the current trajectory started
    k_settle: int = -1
    deadline_k: int = 0
    hard_deadline_k: int = 0
    traj: np.ndarray | None = None  # (1, K, 2)
    traj_duration: float = 0.0
    traj_points: list | None = None  # traj[0] as lists of floats
    traj_end: tuple[float, float] | None = None  # its last point
    target: np.ndarray | None = None  # (1, 3)  sit / get-up / seated idle
    obj_pos: np.ndarray | None = None  # (1, 3)
    obj_yaw: np.ndarray | None = None  # (1,)
    corners: np.ndarray | None = None  # (1, 8, 3)
    hold_xy: np.ndarray | None = None  # standing idle
    future: np.ndarray | None = None  # (n, 10, 2) the follow goal's points per control step of traj
    distance: float = float("nan")
    replans: int = 0
    start_replans: int = 0
    failed_replans: int = 0
    last_replan_k: int = -10**9
    max_penetration: float = 0.0
    penetration_object: str | None = None
    fell: bool = False
    reason: str | None = None
    history: list = field(default_factory=list)  # (k, trigger, new phase)

    @property
    def finished(self) -> bool:
        return self.phase in FINAL_PHASES

    @property
    def succeeded(self) -> bool:
        return self.phase is Phase.DONE

    def metrics(self) -> dict:
        s = self.step
        dur = (self.k_end - self.k_start) * DT if self.k_start >= 0 and self.k_end >= 0 else 0.0
        return {**s.to_dict(), "status": self.phase.value, "success": self.succeeded,
                "start_s": round(self.k_start * DT, 4) if self.k_start >= 0 else None,
                "duration_s": round(dur, 4),
                "final_root_target_distance_m": None if not math.isfinite(self.distance) else round(self.distance, 4),
                "max_penetration_m": round(self.max_penetration, 5), "penetration_object": self.penetration_object,
                "fell": self.fell, "replans": self.replans, "start_replans": self.start_replans,
                "failed_replans": self.failed_replans, "reason": self.reason}


def _future_table(traj: np.ndarray, duration: float) -> np.ndarray:
    """simulation.observations.future_points of a trajectory (1, K, 2) for every
    control step until all ten points rest on its end, computed in one batch when
    the trajectory starts: row j is future_points(traj, [j])[0]; later steps use the
    last row (identical from there on)."""
    k = traj.shape[1]
    n = int(math.ceil(max(duration, (k - 1) * O.TRAJ_DT) / DT)) + 2
    return O.future_points(np.broadcast_to(traj, (n,) + traj.shape[1:]), np.arange(n))


def _traj_point(traj, t: float) -> tuple[float, float]:
    """trajectory_at for one (K, 2) trajectory (an array or, cheaper per call, its
    rows as lists) and one time, in plain Python."""
    k = len(traj)
    u = min(max(t / O.TRAJ_DT, 0.0), k - 1.0)
    i0 = min(int(u), k - 2)
    w = u - i0
    a, b = traj[i0], traj[i0 + 1]
    return (a[0] * (1 - w) + b[0] * w, a[1] * (1 - w) + b[1] * w)


class Scheduler:
    """Runs expanded steps: `begin(k, bs)`, then per control step `update(k, bs)`,
    `policy` and `goal(bs)`; `state` tells when it is over and `failure` why."""

    def __init__(self, steps: Sequence[Step], scene_model, planner: PathPlanner | None = None, *,
                 hold_s: float = HOLD_S, sit_settle_s: float = SIT_SETTLE_S,
                 getup_settle_s: float | None = None):
        self.steps = list(steps)
        self.scene_model = scene_model
        self.planner = planner
        self.hold_k = int(round(hold_s / DT))
        self.sit_settle_k = int(round(sit_settle_s / DT))
        self.getup_settle_k = int(round((GETUP_SETTLE_S if getup_settle_s is None else getup_settle_s) / DT))
        self.runs = [StepRun(s) for s in self.steps]
        self.index = -1
        self.state = JobState.READY
        self.failure: str | None = None
        self.k = 0
        self.paths: list[dict] = []
        self.events: list[dict] = []
        for s in self.steps:
            if s.leg is not None:
                self._record_path(s, "planned", "expansion", s.leg, k=None)

    # -- accessors ------------------------------------------------------------
    @property
    def current(self) -> StepRun | None:
        return self.runs[self.index] if 0 <= self.index < len(self.runs) else None

    @property
    def policy(self) -> str:
        return self.current.step.policy

    @property
    def step_index(self) -> int:
        return self.index if self.current is not None else -1

    @property
    def action_index(self) -> int:
        c = self.current
        return c.step.action_index if c is not None else -1

    @property
    def replans(self) -> int:
        return sum(r.replans for r in self.runs)

    # -- transitions ------------------------------------------------------------
    def fire(self, run: StepRun, trigger: Trigger, k: int | None = None) -> Phase:
        """Apply one transition of TRANSITIONS to `run` (TransitionError if not allowed)."""
        new = TRANSITIONS.get((run.phase, trigger))
        if new is None:
            raise TransitionError(f"step {run.step.index} ({run.step.label}): no transition from "
                                  f"{run.phase.value} on {trigger.value}")
        k = self.k if k is None else k
        run.history.append((k, trigger.value, new.value))
        run.phase = new
        if new in FINAL_PHASES:
            run.k_end = k
        return new

    def _event(self, kind: str, **kw) -> None:
        self.events.append({"k": self.k, "t": round(self.k * DT, 4), "event": kind, **kw})

    # -- running --------------------------------------------------------------
    def begin(self, k: int, bs: O.BodyStates) -> JobState:
        if self.state is not JobState.READY:
            raise TransitionError("begin() called twice")
        self.k = k
        self.state = JobState.RUNNING
        if not self.runs:
            self.state = JobState.SUCCEEDED
            return self.state
        self._start(0, k, bs)
        return self.state

    def _start(self, i: int, k: int, bs: O.BodyStates) -> None:
        self.index = i
        run = self.runs[i]
        s = run.step
        run.k_start = k
        root = bs.pos[0, 0]
        if s.kind in ("walk", "follow"):
            leg = s.leg
            if (s.plan_start is not None and self.planner is not None
                    and math.hypot(root[0] - s.plan_start[0], root[1] - s.plan_start[1]) > START_REPLAN_DISTANCE):
                new = self._replan_leg(run, root[:2], keep_line=True)
                if new is not None:
                    leg = new
                    run.start_replans += 1
                    self._record_path(s, "replanned", "start", leg, k)
            if s.kind == "walk" and self.planner is not None:
                turned = self._turn_start(leg, root[:2], float(O.heading_yaw(bs.rot[:1, 0])[0]))
                if turned is not None:
                    leg = turned
                    self._record_path(s, "replanned", "turn at the start", leg, k)
            self._set_traj(run, leg, k)
            run.deadline_k = k + int(math.ceil((leg.duration + FOLLOW_EXTRA_S) / DT))
            run.hard_deadline_k = k + int(math.ceil(3 * (leg.duration + FOLLOW_EXTRA_S) / DT))
        elif s.kind == "idle" and not s.seated:
            run.hold_xy = root[:2].copy()
            run.traj = np.repeat(run.hold_xy[None, None, :], 2, axis=1)
            run.traj_duration = 0.0
            run.k_traj0 = k
            run.future = _future_table(run.traj, 0.0)
            run.deadline_k = k + int(round(s.seconds / DT))
        else:
            oi = self.scene_model.objects[s.object_id]
            seat = step_seat(oi, s.seat)
            pos, yaw, corners = np.asarray(oi.goal_pos, float), oi.goal_yaw, np.asarray(oi.bbox_corners, float)
            if s.seat is not None:  # a place: shown as the middle of the object moved there (as in training)
                pos, yaw, corners = O.place_goal_frame(pos, yaw, corners, oi.seat.center, oi.seat.facing_yaw,
                                                       seat.center, seat.facing_yaw, seat.seat.front_offset)
            run.obj_pos = pos.reshape(1, 3)
            run.obj_yaw = np.array([yaw])
            run.corners = corners.reshape(1, 8, 3)
            if s.kind == "getup":
                run.target = O.getup_target(bs, seat.facing[None, :])
                run.deadline_k = k + int(round(s.timeout_s / DT))
            else:
                run.target = np.asarray(seat.sit_target, float).reshape(1, 3)
                secs = s.seconds if s.kind == "idle" else s.timeout_s
                run.deadline_k = k + int(round(secs / DT))
        self.fire(run, Trigger.START, k)
        self._event("start", step=i, label=s.label)

    def _turn_start(self, leg: Leg, root_xy: np.ndarray, heading: float) -> Leg | None:
        """The walk `leg` from `root_xy` set off first at most TURN_STEP_DEG from
        `heading` when its path turns away more than TURN_START_DEG; None when it
        need not, or the side step is blocked or cannot be planned on from."""
        traj = np.asarray(leg.trajectory, float).reshape(-1, 2)
        far = np.linalg.norm(traj - root_xy, axis=1) > 0.5
        if not far.any():
            return None
        ahead = traj[int(np.argmax(far))] - root_xy
        turn = math.remainder(math.atan2(ahead[1], ahead[0]) - heading, 2 * math.pi)
        if abs(turn) <= math.radians(TURN_START_DEG):
            return None
        side = heading + math.copysign(math.radians(TURN_STEP_DEG), turn)
        step = root_xy + TURN_STEP_M * np.array([math.cos(side), math.sin(side)])
        if not self.planner.path_free(np.stack([root_xy, step])):
            return None
        try:
            on = self.planner.to_point(step, leg.goal, via=leg.via)
        except planning_error_types() + (InputError, ValueError):
            return None
        return self.planner.along(np.concatenate([root_xy[None], on.waypoints]))

    def _set_traj(self, run: StepRun, leg: Leg, k: int) -> None:
        run.traj = np.asarray(leg.trajectory, float).reshape(1, -1, 2)
        run.traj_points = run.traj[0].tolist()  # for the per-step checks, as plain floats
        run.traj_end = tuple(run.traj_points[-1])
        run.traj_duration = float(leg.duration)
        run.k_traj0 = k
        run.future = _future_table(run.traj, run.traj_duration)

    def _record_path(self, s: Step, kind: str, reason: str, leg: Leg, k: int | None) -> None:
        self.paths.append({"step_index": s.index, "action_index": s.action_index, "kind": kind, "reason": reason,
                           "time": None if k is None else round(k * DT, 4),
                           "points": np.asarray(leg.waypoints, float).copy(),
                           "trajectory": np.asarray(leg.trajectory, float).copy(),
                           "duration": round(float(leg.duration), 4)})

    def _replan_leg(self, run: StepRun, root_xy: np.ndarray, *, blocked_from: float | None = None,
                    keep_line: bool = False) -> Leg | None:
        """A new leg from the root to the step's goal: walks go to the same end
        point (through the planned leg's via point with `keep_line`, at the start;
        the shortest way when off the trajectory); a follow rejoins the user's path
        ahead (past `blocked_from` seconds of the current trajectory when the path
        ahead is blocked) and goes on along it."""
        s = run.step
        try:
            if s.kind == "walk":
                return self.planner.to_point(root_xy, run.traj[0, -1] if run.traj is not None else s.leg.goal,
                                             via=s.leg.via if keep_line else None)
            traj = s.leg.trajectory if run.traj is None else run.traj[0]
            t_rel = (self.k - run.k_traj0) * DT if run.traj is not None else 0.0
            i_now = int(min(max(t_rel / O.TRAJ_DT, 0), len(traj) - 1))
            j = min(len(traj) - 1, i_now + int(round(1.0 / O.TRAJ_DT)))
            if blocked_from is not None:
                j = min(len(traj) - 1, int(round(blocked_from / O.TRAJ_DT)))
                while j < len(traj) - 1 and not self.planner.path_free(traj[j:j + 1]):
                    j += 1
            join = self.planner.to_point(root_xy, traj[j])
            rest = traj[j + 1:]
            pts = np.concatenate([join.waypoints, rest]) if len(rest) else join.waypoints
            return self.planner.along(pts)
        except planning_error_types() + (InputError, ValueError) as exc:
            run.failed_replans += 1
            self._event("replan_failed", step=s.index, reason=str(exc))
            return None

    def _replan(self, run: StepRun, root_xy: np.ndarray, reason: str, k: int, blocked_from: float | None = None
                ) -> bool:
        run.last_replan_k = k
        leg = self._replan_leg(run, root_xy, blocked_from=blocked_from)
        if leg is None:
            return False
        self.fire(run, Trigger.REPLAN, k)
        run.replans += 1
        self._set_traj(run, leg, k)
        run.deadline_k = min(max(run.deadline_k, k + int(math.ceil((leg.duration + FOLLOW_EXTRA_S) / DT))),
                             run.hard_deadline_k)
        self._record_path(run.step, "replanned", reason, leg, k)
        self._event("replan", step=run.step.index, reason=reason)
        return True

    def _fallen(self, run: StepRun, bs: O.BodyStates, fall_contact: bool) -> str | None:
        head = float(bs.pos[0, HEAD, 2])
        pelvis = float(bs.pos[0, 0, 2])
        if fall_contact:
            return f"the pelvis, torso or head touched the floor (head {head:.2f} m, pelvis {pelvis:.2f} m)"
        standing = run.step.policy == "follow"
        if standing:
            if fallen_standing_heights(head, pelvis):
                return f"head {head:.2f} m / pelvis {pelvis:.2f} m below the standing limits (0.9 / 0.5 m)"
        elif head < SEATED_HEAD_MIN:
            return f"head {head:.2f} m below {SEATED_HEAD_MIN} m"
        return None

    def update(self, k: int, bs: O.BodyStates, fall_contact: bool = False) -> JobState:
        """Advance the machine with the state after control step `k`."""
        if self.state is not JobState.RUNNING:
            return self.state
        self.k = k
        run = self.current
        s = run.step
        why = self._fallen(run, bs, fall_contact)
        if why is not None:
            run.fell = True
            run.reason = f"fell: {why}"
            self.fire(run, Trigger.FALL, k)
            self._fail(f"the character fell during step {s.index} ({s.label}) at t={k * DT:.2f} s: {why}")
            return self.state
        root = bs.pos[0, 0]
        x, y, z = root.tolist()  # plain floats: the same arithmetic, without numpy scalars
        elapsed_k = k - run.k_start
        if s.kind in ("walk", "follow"):
            traj = run.traj[0]
            end_x, end_y = run.traj_end
            d = math.hypot(x - end_x, y - end_y)
            t_rel = (k - run.k_traj0) * DT
            inside = t_rel >= run.traj_duration - 1e-9 and d < FOLLOW_END_RADIUS
            run.distance = d
            if run.phase is Phase.ACTIVE and self.planner is not None:
                ex, ey = _traj_point(run.traj_points, t_rel)
                dev = math.hypot(x - ex, y - ey)
                can = (k - run.last_replan_k) * DT >= REPLAN_MIN_INTERVAL_S and run.replans < MAX_REPLANS_PER_STEP
                if can and dev > REPLAN_DEVIATION:
                    self._replan(run, root[:2].copy(), f"off the trajectory by {dev:.2f} m", k)
                elif (can and s.kind == "follow" and elapsed_k % BLOCK_CHECK_EVERY == 0
                      and t_rel < run.traj_duration):
                    # a user's path may cross obstacles; planned walks are free by construction
                    t_end = min(t_rel + BLOCK_LOOKAHEAD_S, run.traj_duration)
                    i0 = int(t_rel / O.TRAJ_DT)
                    i1 = min(len(traj), int(math.ceil(t_end / O.TRAJ_DT)) + 1)
                    ahead = traj[i0:i1]
                    if len(ahead) >= 2 and not self.planner.path_free(ahead):
                        self._replan(run, root[:2].copy(), "path ahead blocked", k, blocked_from=t_end)
        elif s.kind == "idle":
            if s.seated:
                run.distance = float(np.linalg.norm(root - run.target[0]))
            else:
                run.distance = math.hypot(x - run.hold_xy[0], y - run.hold_xy[1])
            if k >= run.deadline_k:
                self.fire(run, Trigger.ENTER, k)
                self.fire(run, Trigger.HOLD, k)
                self._finish_step(k, bs)
            return self.state
        else:
            tx, ty, tz = run.target[0].tolist()
            d = math.sqrt((x - tx) ** 2 + (y - ty) ** 2 + (z - tz) ** 2)
            run.distance = d
            inside = d < OBJECT_RADIUS or (s.kind == "getup" and stood_up(bs, run.target[0]))
        if run.phase is Phase.ACTIVE and inside:
            self.fire(run, Trigger.ENTER, k)
            run.k_settle = k
        elif run.phase is Phase.SETTLING and not inside:
            self.fire(run, Trigger.LEAVE, k)
        if run.phase is Phase.SETTLING and k - run.k_settle >= self._hold_k(s.kind):
            self.fire(run, Trigger.HOLD, k)
            self._finish_step(k, bs)
            return self.state
        if k >= run.deadline_k:
            run.reason = f"timed out after {(k - run.k_start) * DT:.1f} s, {run.distance:.2f} m from the target"
            self.fire(run, Trigger.TIMEOUT, k)
            self._fail(f"step {s.index} ({s.label}) timed out after {(k - run.k_start) * DT:.1f} s; "
                       f"the root was {run.distance:.2f} m from its target")
        return self.state

    def _hold_k(self, kind: str) -> int:
        """Control steps a step of `kind` must stay inside its target to be done."""
        return {"sit": self.sit_settle_k, "getup": self.getup_settle_k}.get(kind, self.hold_k)

    def _finish_step(self, k: int, bs: O.BodyStates) -> None:
        self._event("done", step=self.index)
        if self.index + 1 < len(self.runs):
            self._start(self.index + 1, k, bs)
        else:
            self.state = JobState.SUCCEEDED
            self._event("finished")

    def _fail(self, reason: str) -> None:
        self.state = JobState.FAILED
        self.failure = reason
        self._event("failed", reason=reason)

    def abort(self, reason: str, k: int | None = None) -> None:
        """Stop from outside (time limit, NaN, cancel): the running and pending steps
        become ABORTED and the job fails with `reason`."""
        if k is not None:
            self.k = k
        for run in self.runs:
            if not run.finished:
                if run.phase is not Phase.PENDING:
                    run.reason = reason
                self.fire(run, Trigger.ABORT, self.k)
        if self.state in (JobState.RUNNING, JobState.READY):
            self._fail(reason)

    def note_penetration(self, depth: float, object_id: str | None) -> None:
        run = self.current
        if run is not None and depth > run.max_penetration:
            run.max_penetration = depth
            run.penetration_object = object_id

    # -- policy input -----------------------------------------------------------
    def goal(self, bs: O.BodyStates, hinv: np.ndarray | None = None) -> np.ndarray:
        """The current step's goal features (1, goal_dim) for its policy; `hinv`:
        simulation.observations.heading_inverse(bs) when the caller has it."""
        run = self.current
        if run.step.policy == "follow":
            j = min(self.k - run.k_traj0, len(run.future) - 1)
            return O.follow_goal(bs, run.future[j:j + 1], hinv)
        return O.object_goal(bs, run.obj_pos, run.obj_yaw, run.corners, run.target, hinv)

    # -- results ------------------------------------------------------------------
    def step_metrics(self) -> list[dict]:
        return [r.metrics() for r in self.runs]

    def action_metrics(self, actions: Sequence[Any]) -> list[dict]:
        """Per user action: its steps together (success when all of them succeeded;
        an action that needed no step, e.g. get_up while standing, succeeds at once)."""
        out = []
        for j, act in enumerate(actions):
            runs = [r for r in self.runs if r.step.action_index == j]
            started = [r for r in runs if r.k_start >= 0]
            main = runs[-1] if runs else None
            if runs:
                t0 = min((r.k_start for r in started), default=-1)
                t1 = max((r.k_end for r in started if r.k_end >= 0), default=-1)
                dur = (t1 - t0) * DT if t0 >= 0 and t1 >= 0 else 0.0
            else:
                dur = 0.0
            pen = max((r.max_penetration for r in runs), default=0.0)
            pen_obj = next((r.penetration_object for r in runs if r.max_penetration == pen and pen > 0), None)
            d = main.distance if main is not None else float("nan")
            out.append({
                "index": j, "do": act.do, "label": describe_action(act),
                "status": ("skipped" if not runs else "succeeded" if all(r.succeeded for r in runs)
                           else next((r.phase.value for r in runs if not r.succeeded), "failed")),
                "success": all(r.succeeded for r in runs),
                "steps": [r.step.index for r in runs],
                "duration_s": round(dur, 4),
                "final_root_target_distance_m": round(d, 4) if math.isfinite(d) else None,
                "max_penetration_m": round(pen, 5), "penetration_object": pen_obj,
                "fell": any(r.fell for r in runs), "replans": sum(r.replans for r in runs),
                "note": None if runs else "nothing to do (already in that state)",
            })
        return out


__all__ = [
    "Step", "Leg", "PathPlanner", "ScenePathPlanner", "StepRun", "Scheduler", "Phase", "Trigger", "TRANSITIONS",
    "JobState", "TransitionError", "expand_actions", "required_policies", "describe_action",
    "predicted_standing_spot", "JobVariety", "STYLES", "StyleRanges", "Span", "walk_accel",
]
