"""InterCon's sit task: reach a seat from 1-5 m away and sit on it.

Each env holds one training object (a procedural chair, stool or sofa from the
train split) at the world origin; the character starts 1-5 m away at a random
heading (equivalent to randomising the object's pose, since every observation is in
the character's heading frame). Reward (the paper's): 0.7 r_near + 0.3 r_far while
the root is farther than sqrt(0.5) m from the object, 0.7 r_near + 0.3 when nearer;
r_far = exp(-2 (1.5 - d.v_root)_+^2), r_near = exp(-10 ||target - x_root||^2), the
target 5 cm above the seat-top centre (`target_offset`). Interaction early
termination (IET) ends an episode once the root has spent `iet_steps` steps within
20 cm of the target. With `route_reward`, d and the near/far distance follow the
way round a chair's or sofa's back to its front (approach_route) instead of the
straight line to the object; with `route_field` as well, the way round each piece's
own parts (route_field).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from simulation import furniture as F
from simulation import humanoid as H
from simulation import observations as O
from simulation import scene_model as SM
from simulation import upholstered as U
from simulation.motion import Motion
from training.tasks.common import (CORNER_CONTACT, HEAD, ON_FOOT_ROOT_M, PELVIS, SLIP_SCALE, feet_up_term,
                                   foot_skate_term, foot_slip_term, pelvis_tilt_term, place_states, pose_term,
                                   root_term, sideways_travel_term)
from training.tasks.route_field import RouteFields

SUCCESS_RADIUS = 0.2
TARGET_SPEED = 1.5
# Contact depth into the object that costs nothing (landing on a seat reaches 1-2 cm
# in the evals' normal trials), and the depth at which the penetration penalty
# reaches its full weight (the bar).
PENETRATION_FREE_M = 0.01
PENETRATION_FULL_M = 0.03
NEAR_DISTANCE = np.sqrt(0.5)  # r_far gives way to the near bonus within this (horizontal) distance
PRECISION_SCALE = 200.0  # 1/m^2 of the precision term: 0.92 at 2 cm, 0.49 at 6 cm, ~0 at NEAR_DISTANCE
CENTRING_SCALE = 2000.0  # 1/m^2 of the centring term: 0.82 at 1 cm, 0.45 at 2 cm, 0.17 at 3 cm
ROUTE_CLEARANCE = 0.3  # metres the route round an object keeps from its footprint
STAND_CLEARANCE = 0.3  # metres a standing start's root keeps outside the object's footprint box
SLOTS = {"box": 14, "cylinder": 6}  # fixed geom slots: every env model has one size signature
# With upholstered pieces (mesh hulls) among the objects, slots for as many hulls as
# the mesh path keeps apart; without them the slots (and the models) stay as they were.
MESH_SLOTS = {**SLOTS, "mesh": U.MAX_PARTS}
UNWALLED_KINDS = ("stool",) + U.BACKLESS_FAMILIES  # reached straight from anywhere (approach_route)

Piece = F.Furniture | U.UpholsteredPiece  # a procedural chair / stool / sofa, or an upholstered piece


def _slot_pads(used: dict[str, int], slots: dict[str, int], what: str, object_id: str) -> list[str]:
    """Disabled geoms far below the floor filling each slot kind up to its count: the
    pads never collide, so the physics is the service's (tests/test_parity.py)."""
    lines = []
    for kind, count in slots.items():
        if used.get(kind, 0) > count:
            raise ValueError(f"{what} has more {kind} parts than slots")
        shape = "cylinder" if kind == "cylinder" else "box"  # a mesh slot's pad needs no mesh
        size = "0.01 0.01" if shape == "cylinder" else "0.01 0.01 0.01"
        for i in range(used.get(kind, 0), count):
            lines.append(f'    <geom name="{SM.GEOM_PREFIX}{object_id}:pad_{kind}{i}" type="{shape}" size="{size}" '
                         f'pos="0 0 -5" contype="0" conaffinity="0" rgba="0 0 0 0"/>')
    return lines


def furniture_geoms_xml(furniture: F.Furniture, object_id: str = "seat", slots: dict[str, int] = SLOTS) -> str:
    """The object's parts as the service writes them (simulation.scene_model's one
    writer), padded to the fixed slot counts (`_slot_pads`)."""
    lines, _ = SM.furniture_geoms_xml(furniture, object_id)
    used: dict[str, int] = {}
    for part in furniture.parts:
        used[part.shape] = used.get(part.shape, 0) + 1
    return "\n".join(lines + _slot_pads(used, slots, furniture.kind, object_id))


def object_xml(piece: Piece, object_id: str = "seat", slots: dict[str, int] = SLOTS) -> tuple[str, str]:
    """(world geoms, assets) of one training object, padded to `slots`: a chair /
    stool / sofa's box and cylinder parts, or an upholstered piece's hulls as
    serving makes them from its mesh (simulation.upholstered.collision_hulls) and
    writes them (simulation.scene_model.hull_geoms_xml)."""
    if isinstance(piece, F.Furniture):
        return furniture_geoms_xml(piece, object_id, slots), ""
    assets, lines, _ = SM.hull_geoms_xml(U.collision_hulls(piece), object_id)
    pads = _slot_pads({"mesh": len(lines)}, slots, piece.kind, object_id)
    return "\n".join(lines + pads), "\n".join(assets)


def object_contact_sensors_xml(geoms_xml: str) -> str:
    """One contact sensor per geom of `furniture_geoms_xml`'s text (its pads never
    touch anything, so every object's model has the same sensor count), reading
    whether the character touches that geom and its deepest contact's distance."""
    import re

    names = re.findall(r'<geom name="([^"]+)"', geoms_xml)
    return "\n".join(f'    <contact geom2="{n}" subtree1="pelvis" data="found dist" reduce="mindist" num="1"/>'
                     for n in names)


def object_penetration(sensordata: np.ndarray) -> np.ndarray:
    """The deepest contact of the character with the object over a control step's
    substeps, from `object_contact_sensors_xml`'s readings (envs, substeps, 2 x geoms)."""
    found, dist = sensordata[..., 0::2], sensordata[..., 1::2]
    depth = np.where(found > 0, -dist, 0.0)
    return np.maximum(depth.max(axis=(1, 2)), 0.0)


@dataclass(frozen=True)
class SeatObject:
    furniture: Piece
    position: np.ndarray  # object frame origin in the world (floor under the seat centre)
    yaw: float  # radians
    bbox_corners: np.ndarray  # (8, 3) world
    target: np.ndarray  # (3,) sit target, the task's target_offset above the seat-top centre
    place: F.Seat | None = None  # one of furniture.seats (object frame); None: the whole seat

    @property
    def seat(self) -> F.Seat:
        """The seat sat on, in the object frame: a place of a sofa, or the whole seat."""
        return self.place if self.place is not None else self.furniture.seat

    @cached_property
    def goal_frame(self) -> tuple[np.ndarray, float, np.ndarray]:
        """(position, yaw, bbox corners) as the interaction goal shows the object: its
        pose, or for a place the object moved so its whole seat lies at the place
        (simulation.observations.place_goal_frame, as the service does)."""
        if self.place is None:
            return self.position, self.yaw, self.bbox_corners
        deg = np.degrees(self.yaw)
        whole, place = self.furniture.seat.posed(self.position, deg), self.place.posed(self.position, deg)
        return O.place_goal_frame(self.position, self.yaw, self.bbox_corners, np.asarray(whole.center),
                                  np.radians(whole.facing_yaw_deg), np.asarray(place.center),
                                  np.radians(place.facing_yaw_deg), place.front_offset)

    @staticmethod
    def at_origin(furniture: Piece, place: F.Seat | None = None,
                  target_offset: float = F.SIT_TARGET_OFFSET) -> "SeatObject":
        seat = place if place is not None else furniture.seat
        return SeatObject(furniture, np.zeros(3), 0.0, furniture.bounding_box_corners(),
                          np.asarray(seat.sit_target(target_offset), dtype=float), place)

    @staticmethod
    def from_clip_meta(meta: dict, target_offset: float = F.SIT_TARGET_OFFSET) -> "SeatObject":
        """The object a reference clip was made for, posed as in the clip."""
        o = meta["object"]
        furniture = F.build_furniture(o["kind"], F.dims_from_spec(o["kind"], o["dims"]))
        pos, yaw_deg = np.asarray(o["position"], dtype=float), float(o["yaw_deg"])
        corners = F.pose_points(furniture.bounding_box_corners(), pos, yaw_deg)
        seat = furniture.seat.posed(pos, yaw_deg)
        return SeatObject(furniture, pos, np.radians(yaw_deg), corners, np.asarray(seat.sit_target(target_offset)))

    def features(self, bs: O.BodyStates) -> np.ndarray:
        """object_goal of this one object for every state in `bs`."""
        n = bs.pos.shape[0]
        pos, yaw, corners = self.goal_frame
        return O.object_goal(bs, np.tile(pos, (n, 1)), np.full(n, yaw), np.tile(corners, (n, 1, 1)),
                             np.tile(self.target, (n, 1)))


def sit_clips(tag: str = "sit") -> list[Motion]:
    """Reference clips made for a seat (they carry the seat in their meta)."""
    from training.motion_lib import CLIP_DIR

    clips = [Motion.load(p) for p in sorted(CLIP_DIR.glob("*.npz"))]
    return [m for m in clips if tag in m.tags and (m.meta or {}).get("object")]


def seat_frame_box(obj: SeatObject) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(seat-top centre xy, facing xy, footprint box) of `obj`: the box is (u_min,
    u_max, v_min, v_max) of its bounding box in the seat's frame, u along the facing
    and v to its left, both from the seat centre."""
    seat = obj.seat.posed(obj.position, np.degrees(obj.yaw))
    centre, facing = np.asarray(seat.center[:2]), np.asarray(seat.facing)
    rel = obj.bbox_corners[:, :2] - centre
    u, v = rel @ facing, rel @ np.array([-facing[1], facing[0]])
    return centre, facing, np.array([u.min(), u.max(), v.min(), v.max()])


def approach_route(root_xy: np.ndarray, centre: np.ndarray, facing: np.ndarray, box: np.ndarray,
                   walled: np.ndarray, clearance: float = ROUTE_CLEARANCE) -> tuple[np.ndarray, np.ndarray]:
    """(n, 2) where a walk to each seat heads next and (n,) how long it still is, in
    the plane. A seat with a back (`walled`: chairs and sofas) is entered through
    the front edge of its footprint (`box`, see seat_frame_box): a root whose
    straight line to the seat centre leaves the box by a side or the back goes
    first to a point `clearance` ahead of the front corner on its side (and up to
    `clearance` out from it, while the seat centre stays in view through the front
    edge from there); from behind the back, before that, to a point `clearance`
    behind and out from the back corner. A stool is reached straight from
    anywhere. `centre`, `facing`: (n, 2); `box`: (n, 4)."""
    across = np.stack([-facing[:, 1], facing[:, 0]], 1)
    rel = root_xy - centre
    u, v = np.sum(rel * facing, 1), np.sum(rel * across, 1)
    u_min, u_max, v_min, v_max = box.T
    side = np.where(v >= 0, 1.0, -1.0)
    v_side = np.where(v >= 0, v_max, v_min)
    inside = (u >= u_min) & (u <= u_max) & (v >= v_min) & (v <= v_max)
    # the line from the seat centre out to the root crosses the front edge (not a side)
    through_front = (u > 0) & (u_max * np.abs(v) <= np.abs(v_side) * u + 1e-6)
    direct = ~walled | inside | through_front
    behind = ~direct & (u < u_min) & (v < v_max + clearance) & (v > v_min - clearance)
    # out from the front corner by `clearance` (a body walking round keeps off the
    # arm), but no farther than the line from the seat centre through the corner
    out_front = np.minimum(clearance, np.abs(v_side) * clearance / np.maximum(u_max, 1e-6))
    corner_front = np.stack([u_max + clearance, v_side + side * out_front], 1)
    corner_back = np.stack([u_min - clearance, v_side + side * clearance], 1)
    here = np.stack([u, v], 1)
    to_seat = np.linalg.norm(corner_front, axis=1)
    length = np.where(direct, np.linalg.norm(here, axis=1),
                      np.where(behind, np.linalg.norm(here - corner_back, axis=1)
                               + np.linalg.norm(corner_back - corner_front, axis=1),
                               np.linalg.norm(here - corner_front, axis=1)) + to_seat)
    way = np.where(direct[:, None], 0.0, np.where(behind[:, None], corner_back, corner_front))
    return centre + way[:, :1] * facing + way[:, 1:] * across, length


def is_around_clip(motion: Motion) -> bool:
    """A sit-down that walks round the object from behind its back
    (`training/motions/generate.py:around_path`)."""
    return "_around_" in motion.name


def seated_frames(motion: Motion) -> np.ndarray:
    """Mask of the frames in which the clip's pelvis rests on its seat."""
    t = np.arange(motion.num_frames)
    phases = motion.meta.get("phases", {})
    if "seated" in motion.tags:
        return np.ones(motion.num_frames, dtype=bool)
    if "seated_from" in phases:
        return t >= phases["seated_from"]
    if "seat_off" in phases:
        return t < phases["seat_off"]
    return np.zeros(motion.num_frames, dtype=bool)


def _seated_behind_front(motion: Motion) -> float:
    """How far behind its seat's front edge the clip's pelvis sits."""
    seat = motion.meta["seat"]
    yaw = np.radians(seat["facing_yaw_deg"])
    facing = np.array([np.cos(yaw), np.sin(yaw)])
    front = np.asarray(seat["center"][:2]) + seat["front_offset"] * facing
    return float(np.dot(front - np.asarray(motion.meta["seated_pelvis"][:2]), facing))


def clips_for_seat(clips: list[Motion], seat: F.Seat) -> list[Motion]:
    """The clips of the one seat that fits `seat` best: not higher (seated frames
    are then raised onto it; a lower clip never sinks into it), as little lower as
    possible, and seating the pelvis at least as far behind the front edge as the
    seat's centre is (align_to_seat moves such a clip forward onto the centre; one
    that sits less deep leaves the pelvis ahead of the centre of a deep seat)."""
    heights = np.array([m.meta["seat"]["height"] for m in clips])
    ok = heights <= seat.height + 1e-6
    if not ok.any():
        ok = heights <= heights.min() + 1e-6
    score = {}
    for m, h, fits in zip(clips, heights, ok):
        if fits:
            key = (round(float(h), 3), m.meta["object"]["kind"])
            score[key] = (seat.height - h) + max(0.0, seat.front_offset - _seated_behind_front(m))
    best = min(score, key=score.get)
    return [m for m in clips if (round(m.meta["seat"]["height"], 3), m.meta["object"]["kind"]) == best]


def align_to_seat(motion: Motion, seat: F.Seat) -> tuple[np.ndarray, np.ndarray]:
    """The clip's frames moved so its seat's front edge lands on `seat`'s (the legs
    relate to the front edge, whatever the seat depth) with the same facing; where
    that would seat the pelvis behind the centre of a shallower seat, the clip moves
    forward until the pelvis is on the centre. The seated frames are raised by the
    difference in seat height."""
    clip_seat = motion.meta["seat"]
    clip_yaw = np.radians(clip_seat["facing_yaw_deg"])
    clip_facing = np.array([np.cos(clip_yaw), np.sin(clip_yaw)])
    front_clip = np.asarray(clip_seat["center"][:2]) + clip_seat["front_offset"] * clip_facing
    forward = max(0.0, _seated_behind_front(motion) - seat.front_offset)
    turn = np.radians(seat.facing_yaw_deg) - clip_yaw
    c, s_ = np.cos(turn), np.sin(turn)
    rel = motion.qpos[:, :2] - front_clip
    xy = np.stack([c * rel[:, 0] - s_ * rel[:, 1], s_ * rel[:, 0] + c * rel[:, 1]], 1)
    xy += np.asarray(seat.front_center) + forward * np.asarray(seat.facing)
    qpos, qvel = place_states(motion.qpos, motion.qvel(), xy, np.full(motion.num_frames, turn))
    qpos[seated_frames(motion), 2] += seat.height - clip_seat["height"]
    return qpos, qvel


def aligned_clips(clips: list[Motion], seat: F.Seat):
    """(clip, qpos, qvel) of the clips that fit `seat` best (clips_for_seat), each
    aligned to it (align_to_seat)."""
    for m in clips_for_seat(clips, seat):
        qpos, qvel = align_to_seat(m, seat)
        yield m, qpos, qvel


# Objects of each kind in the training split, and in the held-out split every eval,
# test database and chain uses (the seated databases are keyed by object index).
TRAIN_OBJECTS_PER_KIND = 30
TEST_OBJECTS_PER_KIND = 10


def sit_reward_terms(root, root_vel_xy, direction, d_obj, target, err, precision_vertical: bool,
                     penetration) -> dict[str, np.ndarray]:
    """The sit reward's terms, each (N,), combined by SitTask.evaluate's weights table:
    `near` r_near = exp(-10 err^2); `far` r_far (speed toward the seat, or the route
    round it) while farther than NEAR_DISTANCE, 1 within it (the paper's reward is
    0.7 near + 0.3 far); `precision` and `centring` sharper kernels of the error,
    within NEAR_DISTANCE only; `penetration` the deepest contact past
    PENETRATION_FREE_M, ramped to 1 at PENETRATION_FULL_M (None: no sensors)."""
    far = d_obj > NEAR_DISTANCE
    speed_toward = np.sum(direction * root_vel_xy, axis=1)
    r_far = np.exp(-2.0 * np.maximum(TARGET_SPEED - speed_toward, 0.0) ** 2)
    err_p = err if precision_vertical else np.linalg.norm(target[:, :2] - root[:, :2], axis=1)
    terms = {
        "near": np.exp(-10.0 * err ** 2),
        "far": np.where(far, r_far, 1.0),
        "precision": np.where(far, 0.0, np.exp(-PRECISION_SCALE * err_p ** 2)),
        "centring": np.where(far, 0.0, np.exp(-CENTRING_SCALE * np.sum((target[:, :2] - root[:, :2]) ** 2, axis=1))),
    }
    if penetration is not None:
        over = (penetration - PENETRATION_FREE_M) / (PENETRATION_FULL_M - PENETRATION_FREE_M)
        terms["penetration"] = np.clip(over, 0.0, 1.0)
    return terms


def split_objects_per_kind(split: str) -> int:
    return TRAIN_OBJECTS_PER_KIND if split == "train" else TEST_OBJECTS_PER_KIND


@dataclass
class SitTask:
    episode_s: float = 10.0
    iet_steps: int | None = 30  # None: no interaction early termination
    objects_per_kind: int = TRAIN_OBJECTS_PER_KIND
    split: str = "train"
    start_distance: tuple[float, float] = (1.0, 5.0)
    clip_init_prob: float = 0.7  # share of resets from sit clips aligned to the env's seat
    # Of those, the share drawn from the turn and lowering (the last `lowering_s`
    # before a sit-down clip's pelvis rests on the seat, and its first half second
    # seated) rather than uniformly: the approach is ~9 s of a ~10 s clip, and
    # uniform starts leave the part a walker cannot do already to one start in five.
    lowering_share: float = 0.0
    lowering_s: float = 3.0
    # Episodes that start seated run their full length, without IET: the only ones
    # that teach holding the seat (with IET they end after 1 s, and a policy trained
    # so kicks its legs out and falls off a stool within 2 s).
    hold_seated_starts: bool = False
    # Share of standing starts just in front of the seat (this far ahead of its front
    # edge, any heading), where the service's walk hands over to the sit policy:
    # between the clip starts in the turn and the eval's 1-5 m.
    front_start_share: float = 0.0
    front_start_m: tuple[float, float] = (0.25, 0.7)  # root ahead of the front edge: the feet clear it
    # Share of the 1-5 m standing starts placed behind the seat (within 60 degrees of
    # its back): the walk round the object is where the session-7 policy failed most
    # (0.42 against 0.97 in front); the rest keep a uniform bearing.
    behind_start_share: float = 0.0
    # Share of the other clip starts (not the lowering) drawn from the walk round the
    # object of the around clips (before their turn): standing behind a sofa, the
    # policy walks up to its back and stays there, a local optimum that starts part
    # way round break.
    around_share: float = 0.0
    # r_far's direction and the near/far switch follow the way round a chair's or
    # sofa's back to its front (approach_route) instead of the straight line to the
    # seat: by that line, standing at a sofa's back is within sqrt(0.5) m of the
    # seat and earns the near bonus (0.3 a step), a local optimum the session-8
    # policy took from 88 % of the starts behind a sofa. In front of the seat the
    # two are the same.
    route_reward: bool = False
    # With route_reward: the way round follows a walk-length field round the piece's
    # own parts (training.tasks.route_field) instead of its footprint box. The box's
    # front corner on a chaise or corner sofa is the far end of the deck or the
    # other run, and the line from there to the seat crosses it: the session-22 sit
    # fell on 0.45 of the side starts at held-out chaises (front starts: none).
    route_field: bool = False
    # Weight of a horizontal precision term added within the near distance,
    # exp(-PRECISION_SCALE ||target_xy - root_xy||^2): r_near's kernel barely tells
    # 2 cm from 6 cm (0.996 against 0.965), and the session-9 policy sat 45 mm off
    # the seat centre horizontally where the reference clips sit 20 mm off. 0: the
    # paper's reward.
    precision_reward: float = 0.0
    # The precision term measures the 3D error instead: on chairs and stools the
    # 140.7M policy sat 12-19 mm lower than the reference clips (which on high seats
    # rest on the thighs over the front edge), and that is most of the error left.
    precision_vertical: bool = False
    # Weight of a sharper horizontal term, exp(-CENTRING_SCALE ||target_xy - root_xy||^2),
    # within the near distance: the root cannot get nearer than ~45 mm below the
    # target on a chair or sofa (thighs of radius 0.055 m through the hip joints), so
    # the error bar is met only with the horizontal part small, and at the
    # 184.1M policy's 30 mm mean (per-seat biases of up to 41 mm along the facing) the
    # 3D precision term's slope is a third of this one's (a seventh at 20 mm).
    centring_reward: float = 0.0
    # IET counts only the steps within the radius where the root has slowed below
    # this speed (m/s): with the plain count, episodes end 1 s after the root enters
    # the radius while it is still coming down (at +0.5 s it is ~20 mm above where
    # it settles), so the settled pose's precision is trained only by the seated
    # starts. None: the paper's count.
    iet_settle_speed: float | None = None
    # Weight of a penalty on the character's deepest contact with the object past
    # PENETRATION_FREE_M, full at PENETRATION_FULL_M (read from contact sensors the
    # training models then carry): the paper has none, and one start in ~1000
    # behind a sofa leaned over its back 5 cm into it. 0: no penalty, no sensors.
    penetration_penalty: float = 0.0
    # Sit on each place of a sofa (simulation.furniture.seat_positions: its cushions,
    # numbered from the sitter's left) instead of its middle only: the shipped policy,
    # trained on the middle, sits on an end place of a held-out sofa in 0 of 120
    # trials (success 0.99 on chairs and stools in the same run). The objects list
    # then holds one entry per place, so object indices differ from the default's.
    seat_places: bool = False
    # How far above the seat-top centre the root target is (the observation's target
    # and every reward and success test against it). The service's is
    # F.SIT_TARGET_OFFSET (why 5 cm: its comment there); a policy trained on another
    # offset ships with the constant changed to it.
    target_offset: float = F.SIT_TARGET_OFFSET
    # Weight of follow's penalty on feet sliding on the floor
    # (training.tasks.common.foot_slip_term), in the approach, the lowering and the
    # rise: the session-17 sit skated on 0.180 of its contact pairs, the get-up on
    # 0.338 (reference clips 0.003 / 0.000). 0: the paper's reward.
    slip_penalty: float = 0.0
    # Weight of the per-foot skate penalty (training.tasks.common.foot_skate_term,
    # the skating figure as a term; as follow's `skate_penalty`). 0: none.
    skate_penalty: float = 0.0
    # Whether the skate penalty also counts within the success radius of the target
    # (sitting down and seated). Off: there the feet are seated_feet_penalty's. A
    # penalty that only counts feet within 2 cm of the floor is dodged by holding
    # them just above it, and seated that costs nothing: at skate_penalty 3.0 the
    # seated frames with both feet off the floor went 0.18 -> 0.54 in 1.9M env-steps
    # while the walk's skating stayed (session 28).
    skate_seated: bool = True
    # Weight of a penalty on feet off the floor (training.tasks.common.feet_up_term)
    # while the root is within the success radius of the target (sitting down and
    # seated). With the target lowered to a seated pelvis's height (session 23) the
    # fine-tuned policy lifted its feet to tilt the thighs and drop the pelvis the
    # last centimetre: frames with no foot on the floor 0.17 -> 0.48 in 1.4M env-steps.
    seated_feet_penalty: float = 0.0
    # Weights of the on-foot travel and tilt penalties (training.tasks.common:
    # sideways_travel_term, pelvis_tilt_term). The 299M sit strafed to the seat at a
    # median 0.66 m/s sideways with its pelvis tilted 18 degrees (its reference clips:
    # 0.10 m/s, 1 degree): a held-out classifier tells its on-foot transitions from the
    # clips' on the root alone (AUC 0.996; session 30). 0: none.
    sideways_penalty: float = 0.0
    tilt_penalty: float = 0.0
    # The walk teacher (training.ppo_amp: `ppo.teacher_weight`): while the root is on
    # its feet with more than `teacher_min_distance` of walk left to the seat, the
    # follow policy's action for a path of `teacher_speed` down the reward's route
    # (walk_route) is the actor's target. The sit policy's own walk skates on half
    # its contact pairs there (the follow policy's walks on 0.04).
    teacher_min_distance: float = 1.5
    teacher_speed: float = 1.5
    teacher_accel: float = 1.0  # m/s^2, as follow's trajectories (TrajectoryStyle.accel)
    slip_contact_m: float = CORNER_CONTACT
    slip_scale: float = SLIP_SCALE
    # The procedural kinds (simulation.furniture.KINDS) the objects are drawn from, and
    # the upholstered families (simulation.upholstered.FAMILIES) joining them, every
    # place of a piece an object of its own (as with seat_places); the train split has
    # no club armchairs (U.TEST_ONLY_FAMILIES). `pieces_per_family`
    # None: as many as objects_per_kind.
    kinds: tuple[str, ...] = F.KINDS
    families: tuple[str, ...] = ()
    pieces_per_family: int | None = None
    walk_demos: bool = True  # the discriminator's demos include the library's walks
    root_tracking: bool = False  # the imitation reward also tracks the aligned clip's root
    walk_demo_share: float = 0.3
    max_init_penetration: float = 0.01  # reference frames deeper into the object are skipped
    goal_dim: int = O.OBJECT_GOAL_DIM
    objects: list[SeatObject] = field(default_factory=list)
    _object_table: tuple | None = field(default=None, init=False, repr=False, compare=False)
    assignment_seed: int | None = None  # None: env i holds object i mod count
    # Weight of a pose-tracking term of the rest of the start clip, for episodes
    # started from a reference frame (set by the trainer's annealed curriculum, as
    # for follow); 0 in evaluation.
    imitation_weight: float = 0.0

    def __post_init__(self):
        self.kinds, self.families = tuple(self.kinds), tuple(self.families)  # (given as lists, too)
        if not self.objects:
            samples = [s for kind in self.kinds
                       for s in F.furniture_split(self.split, self.objects_per_kind, kind=kind)]
            pieces = [s.build() for s in samples]
            if self.seat_places:  # every place of a sofa is an object of its own (same geometry)
                self.objects = [SeatObject.at_origin(f, place if len(f.seats) > 1 else None, self.target_offset)
                                for f in pieces for place in f.seats]
            else:
                self.objects = [SeatObject.at_origin(f, None, self.target_offset) for f in pieces]
            per_family = self.pieces_per_family if self.pieces_per_family is not None else self.objects_per_kind
            for family in self.families:
                for sample in U.upholstered_split(self.split, per_family, family=family):
                    piece = sample.build()
                    self.objects += [SeatObject.at_origin(piece, place if len(piece.seats) > 1 else None,
                                                          self.target_offset) for place in piece.seats]
        if not self.objects:
            raise ValueError("the task has no objects: give kinds or families")
        self.slots = MESH_SLOTS if any(isinstance(o.furniture, U.UpholsteredPiece) for o in self.objects) \
            else SLOTS
        self.clips = sit_clips("sit")
        self._init_states: list[tuple[np.ndarray, np.ndarray]] = []
        self._set_reference_clips(self.clips)
        frames = [seat_frame_box(o) for o in self.objects]
        self._route = (np.array([c for c, _, _ in frames]), np.array([f for _, f, _ in frames]),
                       np.array([b for _, _, b in frames]),
                       np.array([o.furniture.kind not in UNWALLED_KINDS for o in self.objects]))
        self._fields = RouteFields.build(self.objects, ROUTE_CLEARANCE) if self.route_field else None

    def _set_reference_clips(self, clips: list[Motion], tracked=lambda m: True) -> None:
        """The clips whose frames start episodes; for each start frame the pose term
        tracks the rest of its clip (joint angles need no alignment to the seat).
        Clips `tracked` rejects (e.g. seated idle for get-up) start without one."""
        for m in clips:  # a reference frame per control step
            if abs(m.fps * H.CONTROL_DT - 1.0) > 1e-6:
                raise ValueError(f"clip {m.name} is at {m.fps} fps; the pose term needs {1 / H.CONTROL_DT:g}")
        self._ref_clips = clips
        self._ref_offset = np.cumsum([0] + [m.num_frames for m in clips])
        self._ref_joints = (np.concatenate([m.qpos[:, 7:] for m in clips]) if clips
                            else np.zeros((0, H.NUM_DOF)))
        self._ref_tracked = [bool(tracked(m)) for m in clips]
        self._ref_number = {id(m): c for c, m in enumerate(clips)}
        # per global frame: the last frame of its clip (the reference holds there)
        self._ref_last = np.repeat(self._ref_offset[1:] - 1, [m.num_frames for m in clips])
        self._ref_lowering = np.concatenate([self._lowering_frames(m) for m in clips]) if clips \
            else np.zeros(0, dtype=bool)
        self._ref_seated = np.concatenate([seated_frames(m) for m in clips]) if clips \
            else np.zeros(0, dtype=bool)
        self._ref_around = np.concatenate([np.full(m.num_frames, is_around_clip(m)) for m in clips]) if clips \
            else np.zeros(0, dtype=bool)
        self._init_refs: list[np.ndarray] = []
        self._root_refs: np.ndarray | None = None  # (objects, reference frames, 4), per build

    def _lowering_frames(self, m: Motion) -> np.ndarray:
        t = np.arange(m.num_frames)
        seated_from = (m.meta or {}).get("phases", {}).get("seated_from")
        if seated_from is None:
            return np.zeros(m.num_frames, dtype=bool)
        return (t >= seated_from - self.lowering_s * m.fps) & (t < seated_from + 0.5 * m.fps)

    def _ref_index(self, clip: Motion, frames: np.ndarray) -> np.ndarray:
        c = self._ref_number[id(clip)]
        if not self._ref_tracked[c]:
            return np.full(len(frames), -1)
        return self._ref_offset[c] + frames

    def _clip_frames_for(self, obj: SeatObject) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Frames of the sit clips made for the seat that fits `obj` best, aligned to it,
        with their reference index (see _set_reference_clips)."""
        if not self.clips:
            return np.zeros((0, H.QPOS_SIZE)), np.zeros((0, H.QVEL_SIZE)), np.zeros(0, np.int64)
        qs, vs, refs = [], [], []
        for m, q, v in aligned_clips(self.clips, obj.seat):
            qs.append(q)
            vs.append(v)
            refs.append(self._ref_index(m, np.arange(m.num_frames)))
        return np.concatenate(qs), np.concatenate(vs), np.concatenate(refs)

    def reference_joints(self, ref_start: np.ndarray, steps: np.ndarray) -> np.ndarray:
        """(n, 28) joint angles of each env's start clip `steps` after its start frame
        (held at the clip's last frame); NaN rows where an episode has no reference."""
        out = np.full((len(ref_start), H.NUM_DOF), np.nan)
        has = ref_start >= 0
        if has.any():
            g = np.minimum(ref_start[has] + steps[has], self._ref_last[ref_start[has]])
            out[has] = self._ref_joints[g]
        return out

    def _note_reference_roots(self, k: int, qpos: np.ndarray, refs: np.ndarray) -> None:
        """Remember where the clips aligned to object `k` put the root (x, y, z,
        heading) at each reference frame: the root term of the imitation reward tracks it."""
        if self._root_refs is None:
            self._root_refs = np.full((len(self.objects), len(self._ref_joints), 4), np.nan, np.float32)
        has = refs >= 0
        yaw = O.heading_yaw(O.quat_to_mat(qpos[has, 3:7]))
        self._root_refs[k, refs[has]] = np.concatenate([qpos[has, :3], yaw[:, None]], axis=1)

    def reference_roots(self, obj_index: np.ndarray, ref_start: np.ndarray, steps: np.ndarray) -> np.ndarray:
        """(n, 4) root x, y, z and heading of each env's start clip, aligned to its
        object, `steps` after the start frame; NaN rows without a reference."""
        out = np.full((len(ref_start), 4), np.nan)
        has = ref_start >= 0
        if has.any() and self._root_refs is not None:
            g = np.minimum(ref_start[has] + steps[has], self._ref_last[ref_start[has]])
            out[has] = self._root_refs[obj_index[has], g]
        return out

    def _imitation(self, task, steps, qpos) -> np.ndarray:
        """Pose term of the rest of the start clip and, with `root_tracking`, a root
        term of where that clip, aligned to the seat, puts the root: joint angles
        alone are met by stepping in place in front of the seat without turning."""
        if self.imitation_weight <= 0.0 or qpos is None or "ref_start" not in task:
            return 0.0
        pose = pose_term(self.reference_joints(task["ref_start"], steps), qpos)
        if not self.root_tracking:
            return self.imitation_weight * pose
        root_ref = self.reference_roots(task["obj_index"], task["ref_start"], steps)
        root = root_term(root_ref, qpos)
        term = np.where(np.isnan(root_ref[:, 0]), pose, 0.5 * pose + 0.5 * root)
        return self.imitation_weight * term

    @property
    def episode_steps(self) -> int:
        return int(round(self.episode_s / H.CONTROL_DT))

    def model_xml(self, obj: SeatObject) -> str:
        """The MJCF of one training object's env: the service's scene model of that
        object at the origin (same writer), plus slot pads and, with a penetration
        penalty, contact sensors (neither changes the physics)."""
        geoms, assets = object_xml(obj.furniture, slots=self.slots)
        sensors = object_contact_sensors_xml(geoms) if self.penetration_penalty > 0 else ""
        return H.humanoid_mjcf(geoms, asset_extra=assets, sensor_extra=sensors)

    def build_models(self, num_envs: int):
        import mujoco

        models = [mujoco.MjModel.from_xml_string(self.model_xml(o)) for o in self.objects]
        valid = [self._valid_frames(m, k) for k, m in enumerate(models)]
        self._init_states = [(q, v) for q, v, _ in valid]
        self._init_refs = [r for _, _, r in valid]
        self._init_lowering, self._init_around = [], []
        for r in self._init_refs:  # start frames by their reference frame's phase
            has, g = r >= 0, np.maximum(r, 0)
            self._init_lowering.append(np.flatnonzero(has & self._ref_lowering[g]))
            self._init_around.append(np.flatnonzero(has & self._ref_around[g] & ~self._ref_lowering[g]
                                                    & ~self._ref_seated[g]))
        self.env_object = np.arange(num_envs) % len(models)
        if self.assignment_seed is not None:
            self.env_object = np.random.default_rng(self.assignment_seed).integers(0, len(models), num_envs)
        return [models[k] for k in self.env_object]

    def _valid_frames(self, model, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Aligned reference frames that don't sink into object `k` (the paper skips
        penetrating frames during reference state init), with their reference index."""
        import mujoco

        qpos, qvel, refs = self._clip_frames_for(self.objects[k])
        self._note_reference_roots(k, qpos, refs)
        data = mujoco.MjData(model)
        obj_geom = np.array([model.geom(i).name.startswith("obj:") for i in range(model.ngeom)])
        keep = np.zeros(len(qpos), dtype=bool)
        for k, q in enumerate(qpos):
            data.qpos[:] = q
            # poses and contacts only: a tenth of mj_forward's time, the same contacts
            mujoco.mj_kinematics(model, data)
            mujoco.mj_collision(model, data)
            n = data.ncon
            pair = data.contact.geom[:n]
            with_object = obj_geom[pair[:, 0]] | obj_geom[pair[:, 1]]
            depth = min(0.0, float(data.contact.dist[:n][with_object].min())) if with_object.any() else 0.0
            keep[k] = depth > -self.max_init_penetration
        return qpos[keep], qvel[keep], refs[keep]

    def object_arrays(self, index: np.ndarray):
        """(position, yaw, bbox corners, target) of each object as the interaction goal
        shows it (SeatObject.goal_frame)."""
        table = self._object_table
        if table is None or table[0] is not self.objects or table[1] != len(self.objects):
            # Stacked once for all objects: gathered per env on every step (0.25 s of a
            # training collection as a per-env list).
            frames = [obj.goal_frame for obj in self.objects]
            columns = (np.stack([f[0] for f in frames]), np.array([f[1] for f in frames]),
                       np.stack([f[2] for f in frames]), np.stack([obj.target for obj in self.objects]))
            table = (self.objects, len(self.objects), columns)
            self._object_table = table
        index = np.asarray(index)
        return tuple(column[index] for column in table[2])

    def reset(self, rng, env_ids, motion_lib):
        n = len(env_ids)
        obj_index = self.env_object[np.asarray(env_ids)]
        qpos, qvel = motion_lib.sample_states(rng, n)
        dist = rng.uniform(*self.start_distance, n)
        bearing = rng.uniform(-np.pi, np.pi, n)
        # (no draw at share 0: the eval's trials stay those of earlier sessions)
        behind = rng.random(n) < self.behind_start_share if self.behind_start_share > 0 else np.zeros(n, bool)
        for i in np.flatnonzero(behind):
            o = self.objects[obj_index[i]]
            back = o.yaw + np.radians(o.seat.facing_yaw_deg) + np.pi
            bearing[i] = back + rng.uniform(-np.pi / 3, np.pi / 3)
        obj_pos = np.stack([self.objects[i].position for i in obj_index])
        xy = self._clear_starts(obj_index, obj_pos[:, :2], bearing, dist)
        front = rng.random(n) < self.front_start_share
        for i in np.flatnonzero(front):
            o = self.objects[obj_index[i]]
            seat = o.seat.posed(o.position, np.degrees(o.yaw))
            facing, across = np.asarray(seat.facing), np.array([-seat.facing[1], seat.facing[0]])
            xy[i] = (np.asarray(seat.front_center) + rng.uniform(*self.front_start_m) * facing
                     + rng.uniform(-0.15, 0.15) * across)
        # Turn the reference frame to a random heading about its own root.
        from simulation.observations import body_states, heading_yaw

        yaw_now = heading_yaw(body_states(qpos, qvel).rot[:, 0])
        qpos, qvel = place_states(qpos, qvel, xy, rng.uniform(-np.pi, np.pi, n) - yaw_now)
        # Reference state init from the sit clips, aligned to each env's own seat.
        from_clip = rng.random(n) < self.clip_init_prob
        ref_start = np.full(n, -1, dtype=np.int64)
        for i in np.flatnonzero(from_clip):
            frames_q, frames_v = self._init_states[obj_index[i]] if self._init_states else ((), ())
            if len(frames_q):
                lowering = self._init_lowering[obj_index[i]]
                around = self._init_around[obj_index[i]]
                if len(lowering) and rng.random() < self.lowering_share:
                    f = lowering[rng.integers(len(lowering))]
                elif self.around_share > 0 and len(around) and rng.random() < self.around_share:
                    f = around[rng.integers(len(around))]
                else:
                    f = rng.integers(len(frames_q))
                qpos[i], qvel[i] = frames_q[f], frames_v[f]
                ref_start[i] = self._init_refs[obj_index[i]][f]
        seated_start = (ref_start >= 0) & self._ref_seated[np.maximum(ref_start, 0)] if len(self._ref_seated) \
            else np.zeros(n, dtype=bool)
        return qpos, qvel, {"obj_index": obj_index, "near_steps": np.zeros(n, dtype=np.int64),
                            "ref_start": ref_start, "iet_exempt": seated_start & self.hold_seated_starts}

    def _clear_starts(self, obj_index, origin, bearing, dist) -> np.ndarray:
        """Standing start points `dist` from each object's `origin` along `bearing`,
        pushed out along the bearing where they would stand within STAND_CLEARANCE
        of its footprint box: a wide sofa's arm reaches past 1 m from its centre,
        and a start in it is a fall from the first step. Nothing is drawn, so every
        other start stays where it was."""
        centre, facing, box = (a[obj_index] for a in self._route[:3])
        across = np.stack([-facing[:, 1], facing[:, 0]], 1)
        ray = np.stack([np.cos(bearing), np.sin(bearing)], 1)
        o = origin - centre
        ends = []  # per axis of the seat frame: where the ray leaves the grown box
        for axis, lo, hi in ((facing, box[:, 0], box[:, 1]), (across, box[:, 2], box[:, 3])):
            start, step = np.sum(o * axis, 1), np.sum(ray * axis, 1)
            bound = np.where(step > 0, hi + STAND_CLEARANCE, lo - STAND_CLEARANCE)
            with np.errstate(divide="ignore", invalid="ignore"):
                ends.append(np.where(np.abs(step) > 1e-9, (bound - start) / step, np.inf))
        return origin + np.maximum(dist, np.minimum(*ends))[:, None] * ray

    def goal(self, task, bs, steps):
        pos, yaw, corners, target = self.object_arrays(task["obj_index"])
        return O.object_goal(bs, pos, yaw, corners, target)

    def demo_amp(self, motion_lib) -> np.ndarray:
        """Reference transitions of the clips aligned to every training object (as for
        reference state init), conditioned on that object. Conditioned on the clips'
        own seats, the demos show 7 objects and the rollouts 90: the discriminator
        then tells them apart by the object alone, whatever the motion. With
        `walk_demos`, the motion library's walks join them (see _walk_demos)."""
        out = []
        for obj in self.objects:
            for m, qpos, qvel in aligned_clips(self.clips, obj.seat):
                bs = O.body_states(qpos, qvel)
                frame = O.amp_frame(bs, qpos, qvel)
                cond = obj.features(bs)[:, :O.OBJECT_FEATURE_DIM]
                seated = seated_frames(m)
                smooth = seated[1:] == seated[:-1]  # no pair across the raise onto this seat
                out.append(np.concatenate([frame[:-1], frame[1:], cond[1:]], axis=1)[smooth])
        if self.walk_demos and motion_lib is not None:
            want = self.walk_demo_share / (1.0 - self.walk_demo_share) * sum(len(o) for o in out)
            out.append(self._walk_demos(motion_lib, int(round(want))))
        return np.concatenate(out)

    def _walk_demos(self, motion_lib, count: int) -> np.ndarray:
        """`count` of the library's locomotion transitions, each conditioned on a
        training object placed as standing starts place it (1-5 m away, any bearing
        and yaw); the walks are a few seconds against minutes of seat clips, so they
        repeat, each time under other placements. The sit clips walk up slowly (about
        0.5 m/s) while r_far asks for 1.5 m/s: with those walks alone the
        discriminator rejects every brisk approach (D -1.1 at 3 m and more, -0.8 near
        the seat), with the condition playing no part in it."""
        walks = []
        for m in motion_lib.motions:
            if "locomotion" in m.tags:
                qv = m.qvel()
                bs = O.body_states(m.qpos, qv)
                walks.append((bs, O.amp_frame(bs, m.qpos, qv)))
        out, total, repeat = [], 0, 0
        while walks and total < count:
            rng = np.random.default_rng(repeat)
            for bs, frame in walks:
                n = len(frame)
                objs = [self.objects[k] for k in rng.integers(len(self.objects), size=n)]
                dist = rng.uniform(*self.start_distance, n)
                bearing = rng.uniform(-np.pi, np.pi, n)
                yaw = rng.uniform(-np.pi, np.pi, n)
                pos = np.zeros((n, 3))
                pos[:, :2] = bs.pos[:, 0, :2] + dist[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], 1)
                corners = np.stack([F.pose_points(o.bbox_corners, p, np.degrees(y))
                                    for o, p, y in zip(objs, pos, yaw)])
                # (the target slot is cut off: the condition is the object features only)
                cond = O.object_goal(bs, pos, yaw, corners, pos)[:, :O.OBJECT_FEATURE_DIM]
                out.append(np.concatenate([frame[:-1], frame[1:], cond[1:]], axis=1))
                total += n - 1
            repeat += 1
        if not out:
            return np.zeros((0, 2 * O.AMP_FRAME_DIM + O.OBJECT_FEATURE_DIM))
        return np.concatenate(out)[:count]

    def bc_pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """Reference (observation, action) pairs for the trainer's behaviour-cloning
        term: the frames of the sit clips aligned to every training object from the
        turn (`lowering_s` before the seat) on, seated frames included, each observed
        as the policy observes that state on that object (character state + object
        goal from simulation.observations), labelled with the action whose PD target is
        a little past the next frame's pose (training/bc.py)."""
        from training.bc import next_pose_actions

        obs, act = [], []
        for obj in self.objects:
            for m, qpos, qvel in aligned_clips(self.clips, obj.seat):
                seated = seated_frames(m)
                keep = (self._lowering_frames(m) | seated)[:-1] & (seated[1:] == seated[:-1])
                if not keep.any():
                    continue
                bs = O.body_states(qpos, qvel)
                o = np.concatenate([O.character_state(bs), obj.features(bs)], axis=1)[:-1]
                obs.append(o[keep])
                act.append(next_pose_actions(qpos)[keep])
        return np.concatenate(obs), np.concatenate(act)

    def bc_motions(self, motion_lib) -> list[Motion]:
        return self.clips

    def demo_goals(self, motion: Motion) -> np.ndarray:
        """The goal a sit clip implies: its own seat and sit target."""
        bs = O.body_states(motion.qpos, motion.qvel())
        return SeatObject.from_clip_meta(motion.meta, self.target_offset).features(bs)

    def amp_condition(self, task, bs):
        """The discriminator also sees the object (features without the target)."""
        return self.goal(task, bs, None)[:, :O.OBJECT_FEATURE_DIM]

    def walk_route(self, obj_index: np.ndarray, root_xy: np.ndarray,
                   obj_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(n, 2) the point the walk to each seat heads for now and (n,) the walk length
        left: with `route_reward` round the footprint box (approach_route), walled seats
        round their parts (route_field); otherwise the object's centre, straight."""
        if not self.route_reward:
            return obj_xy, np.linalg.norm(obj_xy - root_xy, axis=1)
        k = obj_index
        heading_to, d_obj = approach_route(root_xy, *(a[k] for a in self._route))
        if self._fields is not None:  # walled seats round their parts; stools still straight
            walled = self._route[3][k]
            field_to, field_d = self._fields.route(k, root_xy, self._route[0][k])
            heading_to = np.where(walled[:, None], field_to, heading_to)
            d_obj = np.where(walled, field_d, d_obj)
        return heading_to, d_obj

    def teacher_goal(self, task, bs) -> tuple[np.ndarray, np.ndarray]:
        """The walk teacher's input and where it applies: (n, FOLLOW_GOAL_DIM) the
        follow goal of a straight path from the root toward `walk_route`'s point, from
        the root's speed along it up to `teacher_speed` at `teacher_accel` (as follow's
        trajectories: the first point is where the root should be now, here the root
        itself), and (n,) bool: on foot with more than `teacher_min_distance` of walk
        left. Acting alone in the sit eval's envs the teacher walks on 0.09 skating from
        here, 0.16 on distill's constant-speed path (docs/training-log.md, "Session 31")."""
        pos, _, _, _ = self.object_arrays(task["obj_index"])
        root = bs.pos[:, PELVIS]
        heading_to, d_obj = self.walk_route(task["obj_index"], root[:, :2], pos[:, :2])
        delta = heading_to - root[:, :2]
        unit = delta / np.maximum(np.linalg.norm(delta, axis=1), 1e-6)[:, None]
        top, acc = self.teacher_speed, self.teacher_accel
        v0 = np.clip(np.sum(bs.linvel[:, PELVIS, :2] * unit, axis=1), 0.0, top)[:, None]
        t = O.TRAJ_DT * np.arange(O.FOLLOW_POINTS)[None, :]
        t_top = (top - v0) / acc  # when the ramp reaches the top speed
        ramp = np.minimum(t, t_top)
        reach = v0 * ramp + 0.5 * acc * ramp ** 2 + top * (t - ramp)
        points = root[:, None, :2] + unit[:, None] * np.minimum(reach, d_obj[:, None])[..., None]
        applies = (d_obj > self.teacher_min_distance) & (root[:, 2] > ON_FOOT_ROOT_M)
        return O.follow_goal(bs, points), applies

    def evaluate(self, task, bs, steps, qpos=None, sensordata=None):
        pos, _, _, target = self.object_arrays(task["obj_index"])
        root = bs.pos[:, PELVIS]
        heading_to, d_obj = self.walk_route(task["obj_index"], root[:, :2], pos[:, :2])
        to_next = heading_to - root[:, :2]
        direction = to_next / np.maximum(np.linalg.norm(to_next, axis=1), 1e-6)[:, None]
        err = np.linalg.norm(target - root, axis=1)
        terms = sit_reward_terms(root, bs.linvel[:, PELVIS, :2], direction, d_obj, target, err,
                                 self.precision_vertical,
                                 object_penetration(sensordata) if self.penetration_penalty > 0.0 else None)
        weights = {"near": 0.7, "far": 0.3, "precision": self.precision_reward,  # the paper's 0.7 / 0.3
                   "centring": self.centring_reward, "penetration": -self.penetration_penalty}
        reward = terms["near"] * weights["near"] + terms["far"] * weights["far"]
        for name in ("precision", "centring", "penetration"):
            if weights[name]:
                reward = reward + weights[name] * terms[name]
        success = err < SUCCESS_RADIUS
        reward = reward + self._imitation(task, steps, qpos) - self._slip(bs, None if self.skate_seated else success)
        if self.seated_feet_penalty > 0.0:
            reward = reward - self.seated_feet_penalty * success * feet_up_term(bs)
        reward = reward - self._on_foot_penalties(bs)
        counted = success if self.iet_settle_speed is None else \
            success & (np.linalg.norm(bs.linvel[:, PELVIS], axis=1) < self.iet_settle_speed)
        task["near_steps"] += counted
        trunc = (task["near_steps"] >= self.iet_steps) if self.iet_steps else np.zeros_like(success)
        if "iet_exempt" in task:
            trunc = trunc & ~task["iet_exempt"]
        return reward, success, np.zeros_like(success), trunc

    def _slip(self, bs, exempt: np.ndarray | None = None) -> np.ndarray | float:
        """The slip and skate penalties; the skate one not where `exempt` is true."""
        penalty = 0.0
        if self.slip_penalty > 0.0:
            penalty = self.slip_penalty * foot_slip_term(bs, self.slip_contact_m, self.slip_scale)
        if self.skate_penalty > 0.0:
            skate = foot_skate_term(bs)
            penalty = penalty + self.skate_penalty * (skate if exempt is None else np.where(exempt, 0.0, skate))
        return penalty

    def _on_foot_penalties(self, bs) -> np.ndarray | float:
        """The sideways-travel and pelvis-tilt penalties."""
        penalty = 0.0
        if self.sideways_penalty > 0.0:
            penalty = penalty + self.sideways_penalty * sideways_travel_term(bs)
        if self.tilt_penalty > 0.0:
            penalty = penalty + self.tilt_penalty * pelvis_tilt_term(bs)
        return penalty

    def fallen(self, bs):
        return (bs.pos[:, HEAD, 2] < 0.6) | (bs.pos[:, PELVIS, 2] < 0.2)


@dataclass
class GetUpTask(SitTask):
    """InterCon's get-up task: from a seated state, stand up in front of the seat.

    Episodes start seated on the env's object. Until the sit policy's seated-pose
    database exists (training/seated_poses.py), the seated states are reference
    frames of the seated clips aligned to each seat, with penetrating frames
    skipped. The root target is fixed when the episode starts, from the feet
    (`simulation.observations.getup_target`); the reward is r_near only.
    """

    clip_init_prob: float = 1.0
    seated_db: str | None = None  # npz of seated states per object, when available
    # Share of starts drawn from the database on the objects it covers; the rest
    # from the aligned clip frames, so a policy trained on those keeps their skill
    # while it learns the sit policy's seated poses.
    seated_db_share: float = 1.0
    walk_demos: bool = False  # the get-up clips end in steps; the trained policy had only them

    def __post_init__(self):
        super().__post_init__()
        self.init_clips = [m for m in self.clips if "seated" in m.tags] + [
            m for m in sit_clips("getup")]
        self.clips = sit_clips("getup")  # the discriminator's and BC's reference
        # The pose term follows a get-up clip from its start frame; seated idle
        # starts have none (tracking them would teach staying seated).
        self._set_reference_clips(self.init_clips, tracked=lambda m: "getup" in m.tags)

    def _clip_frames_for(self, obj: SeatObject) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Seated frames only: seated idle clips, and get-up clips before the seat-off."""
        qs, vs, refs = [], [], []
        for m, q, v in aligned_clips(self.init_clips, obj.seat):
            seated = seated_frames(m)
            qs.append(q[seated])
            vs.append(v[seated])
            refs.append(self._ref_index(m, np.flatnonzero(seated)))
        return np.concatenate(qs), np.concatenate(vs), np.concatenate(refs)

    def build_models(self, num_envs: int):
        models = super().build_models(num_envs)
        if self.seated_db:
            # States the sit policy produced (training/seated_poses.py) start
            # `seated_db_share` of the episodes on every object the database covers.
            from training.state_db import load_seated_database

            self._db_states = {obj: states for obj, states in load_seated_database(Path(self.seated_db)).items()
                               if obj < len(self._init_states) and len(states[0])}
        return models

    def reset(self, rng, env_ids, motion_lib):
        n = len(env_ids)
        obj_index = self.env_object[np.asarray(env_ids)]
        qpos = np.empty((n, H.QPOS_SIZE))
        qvel = np.empty((n, H.QVEL_SIZE))
        ref_start = np.full(n, -1, dtype=np.int64)
        db = getattr(self, "_db_states", {})
        for i, o in enumerate(obj_index):
            if o in db and rng.random() < self.seated_db_share:
                frames_q, frames_v = db[o]
                f = rng.integers(len(frames_q))
                qpos[i], qvel[i] = frames_q[f], frames_v[f]  # no clip to track
                continue
            frames_q, frames_v = self._init_states[o]
            f = rng.integers(len(frames_q))
            qpos[i], qvel[i] = frames_q[f], frames_v[f]
            ref_start[i] = self._init_refs[o][f]
        facing = np.array([self.objects[o].seat.facing for o in obj_index])
        target = O.getup_target(O.body_states(qpos, qvel), facing)
        return qpos, qvel, {"obj_index": obj_index, "near_steps": np.zeros(n, dtype=np.int64),
                            "target": target, "ref_start": ref_start}

    def goal(self, task, bs, steps):
        pos, yaw, corners, _ = self.object_arrays(task["obj_index"])
        return O.object_goal(bs, pos, yaw, corners, task["target"])

    def evaluate(self, task, bs, steps, qpos=None, sensordata=None):
        err = np.linalg.norm(task["target"] - bs.pos[:, PELVIS], axis=1)
        reward = (np.exp(-10.0 * err ** 2) + self._imitation(task, steps, qpos) - self._slip(bs)
                  - self._on_foot_penalties(bs))
        success = err < SUCCESS_RADIUS
        task["near_steps"] += success
        trunc = (task["near_steps"] >= self.iet_steps) if self.iet_steps else np.zeros_like(success)
        return reward, success, np.zeros_like(success), trunc

    def demo_goals(self, motion: Motion) -> np.ndarray:
        """A get-up clip's goal: its seat, and the target its starting feet give."""
        bs = O.body_states(motion.qpos, motion.qvel())
        obj = SeatObject.from_clip_meta(motion.meta)
        n = motion.num_frames
        facing = np.tile([np.cos(obj.yaw), np.sin(obj.yaw)], (n, 1))
        start = O.BodyStates(bs.pos[:1], bs.rot[:1], bs.linvel[:1], bs.angvel[:1])
        target = np.tile(O.getup_target(start, facing[:1]), (n, 1))
        return O.object_goal(bs, np.tile(obj.position, (n, 1)), np.full(n, obj.yaw),
                             np.tile(obj.bbox_corners, (n, 1, 1)), target)
