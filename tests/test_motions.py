"""Reference motions: clip format (meta), IK, quality checks, and the library itself."""
from __future__ import annotations

import math

import numpy as np
import pytest

from simulation import furniture as F
from simulation import humanoid as H
from simulation.motion import Motion, lowest_point
from training.motion_lib import CLIP_DIR, MotionLibrary
from training.motions import generate as G
from training.motions import ik
from training.motions.build_library import LIMITS, check_clip, clip_stats, foot_slide


def _dof(name):
    return 7 + H.JOINT_NAMES.index(name)


# -- clip format --------------------------------------------------------------


def test_meta_round_trip_and_old_files_load(tmp_path):
    q = np.tile(H.standing_qpos(), (4, 1))
    m = Motion("x", 30.0, q, ("sit",), meta={"seat": {"center": [1.0, 2.0, 0.42]}})
    m.save(tmp_path / "x.npz")
    back = Motion.load(tmp_path / "x.npz")
    assert back.meta == m.meta and back.tags == ("sit",)
    # A clip written before `meta` existed (no such key) still loads, with {}.
    np.savez_compressed(tmp_path / "old.npz", name="old", fps=30.0, qpos=q.astype(np.float32),
                        tags=np.array(["idle"], dtype=object))
    old = Motion.load(tmp_path / "old.npz")
    assert old.meta == {} and old.tags == ("idle",)
    # No meta: nothing extra is written.
    Motion("y", 30.0, q).save(tmp_path / "y.npz")
    with np.load(tmp_path / "y.npz", allow_pickle=True) as z:
        assert "meta" not in z


# -- IK -----------------------------------------------------------------------


def test_ik_reaches_feet_hands_and_head_within_limits():
    s = G.solver()
    rng = np.random.default_rng(3)
    for _ in range(5):
        qt = H.standing_qpos()
        qt[2] = 0.78
        qt[7:] = rng.uniform(H.JOINT_LOWER, H.JOINT_UPPER) * 0.35
        qt[7 + H.JOINT_NAMES.index("right_knee")] = 0.5
        qt[7 + H.JOINT_NAMES.index("left_knee")] = 0.6
        feet = {sd: s.body_pose(qt, f"{sd}_foot") for sd in ik.SIDES}
        hands = {sd: s.body_pose(qt, f"{sd}_hand")[0] for sd in ik.SIDES}
        head = s.body_pose(qt, "head")[1][:, 0]
        t = ik.Targets(pelvis_pos=qt[:3], pelvis_rot=np.eye(3), feet=feet, hands=hands,
                       head_dir=head, posture=qt[7:] * 0.5)
        q, info = s.solve(H.standing_qpos(), t, max_iters=80)
        assert info.foot_pos_err < 5e-4 and info.foot_rot_err < 5e-3
        for sd in ik.SIDES:
            np.testing.assert_allclose(s.body_pose(q, f"{sd}_foot")[0], feet[sd][0], atol=5e-4)
            assert np.linalg.norm(s.body_pose(q, f"{sd}_hand")[0] - hands[sd]) < 0.03
        assert np.all(q[7:] >= H.JOINT_LOWER - 1e-9) and np.all(q[7:] <= H.JOINT_UPPER + 1e-9)


def test_foot_pose_keeps_the_sole_edge_on_the_floor():
    s = G.solver()
    q = H.standing_qpos()
    q[2] = 0.84
    for pitch in (0.0, 0.5, -0.25):
        feet = {"right": ik.foot_pose(0.1, -0.1, 0.2, pitch), "left": ik.foot_pose(-0.1, 0.1, 0.0)}
        q, _ = s.solve(q, ik.Targets(pelvis_pos=q[:3], pelvis_rot=np.eye(3), feet=feet))
        assert abs(lowest_point(q[None])[0]) < 1e-4
        corners = ik.sole_corners(q[None])["right"][0]
        edge = corners[[2, 3]] if pitch > 0 else corners[[0, 1]]  # toe edge / heel edge
        if pitch != 0.0:
            assert np.all(np.abs(edge[:, 2]) < 1e-4)
            assert np.all(corners[:, 2] > -1e-4)


def test_lock_feet_removes_skating():
    m = G.turn_in_place(90)
    q = m.qpos.copy()
    # Drag the whole clip sideways by up to 2 cm with a wobble: the feet skate.
    wobble = 0.02 * np.sin(np.linspace(0, 3 * np.pi, len(q)))
    q[:, 1] += wobble
    assert foot_slide(q)[0] > 0.01
    fixed = ik.lock_feet(q)
    assert foot_slide(fixed)[0] < 1e-3
    np.testing.assert_allclose(fixed[:, :7], q[:, :7])  # the root is left alone


# -- checks -------------------------------------------------------------------


def _stand_clip(n=30):
    return G.turn_in_place(90)  # a real, clean clip to break in various ways


def test_check_clip_flags_each_kind_of_problem():
    good = _stand_clip()
    assert check_clip(good) == []

    bad = Motion("slide", good.fps, good.qpos.copy())
    bad.qpos[:, 0] += np.linspace(0, 0.05, good.num_frames)  # everything drifts 5 cm
    assert any("foot slide" in p for p in check_clip(bad))

    bad = Motion("sink", good.fps, good.qpos.copy())
    bad.qpos[:, 2] -= 0.02
    assert any("floor penetration" in p for p in check_clip(bad))

    bad = Motion("limit", good.fps, good.qpos.copy())
    bad.qpos[:, _dof("right_knee")] = -0.2
    assert any("joint limit" in p for p in check_clip(bad))

    bad = Motion("spike", good.fps, good.qpos.copy())
    bad.qpos[40, _dof("left_elbow")] -= 1.2
    probs = check_clip(bad)
    assert any("spike" in p for p in probs)

    bad = Motion("cross", good.fps, good.qpos.copy())
    bad.qpos[:, _dof("right_hip_x")] = 0.26  # thighs swing into each other
    bad.qpos[:, _dof("left_hip_x")] = -0.26
    assert any("self penetration" in p for p in check_clip(bad))


def test_check_clip_sees_the_furniture_in_meta():
    m = G.seated_idle(0.42, seconds=1.0)
    assert check_clip(m) == []
    sunk = Motion(m.name, m.fps, m.qpos.copy(), m.tags, m.meta)
    sunk.qpos[:, 2] -= 0.05  # buttocks 5 cm into the seat
    assert any("object penetration" in p for p in check_clip(sunk))


def test_generation_is_deterministic():
    a, b = G.side_steps(1), G.side_steps(1)
    np.testing.assert_array_equal(a.qpos, b.qpos)


# -- the library --------------------------------------------------------------

LIBRARY = sorted(CLIP_DIR.glob("*.npz"))


def test_library_has_the_expected_families():
    names = {p.stem for p in LIBRARY}
    for n in ("walk", "walk_slow", "turn_left0", "idle_stand", "idle_stand_b",  # existing
              "walk_start_stop", "turn_left_90", "turn_right_90", "turn_left_180",
              "turn_right_180", "side_step_left", "side_step_right", "back_step"):
        assert n in names, n
    for h in ("035", "042", "044", "046", "050", "055", "060"):
        for n in (f"sit_down_h{h}", f"sit_down_h{h}_b", f"sit_down_h{h}_near", f"sit_down_h{h}_side_left",
                  f"sit_down_h{h}_side_right", f"sit_down_h{h}_side_far", f"seated_idle_h{h}", f"get_up_h{h}"):
            assert n in names, n
    lib = MotionLibrary.from_dir(tags=("locomotion", "idle"))
    assert {"walk", "idle_stand", "walk_start_stop", "back_step"} <= {m.name for m in lib.motions}
    sit = MotionLibrary.from_dir(tags=("sit",))
    assert {m.name for m in sit.motions} >= {"sit_down_h042", "seated_idle_h042"}
    assert all("seated" in m.tags for m in sit.motions if m.name.startswith("seated_idle"))
    getup = MotionLibrary.from_dir(tags=("getup",))
    assert all(m.name.startswith("get_up") for m in getup.motions) and getup.motions
    assert sit.amp_transitions().shape[1] == getup.amp_transitions().shape[1]


@pytest.mark.parametrize("path", LIBRARY, ids=[p.stem for p in LIBRARY])
def test_every_library_clip_passes_the_checks(path):
    m = Motion.load(path)
    assert m.fps == 30.0
    assert check_clip(m) == []


@pytest.mark.parametrize("path", [p for p in LIBRARY if p.stem.startswith(("sit_down", "seated", "get_up"))],
                         ids=lambda p: p.stem)
def test_sit_clips_carry_a_matching_seat(path):
    m = Motion.load(path)
    seat, obj = m.meta["seat"], m.meta["object"]
    furniture = F.build_furniture(obj["kind"], F.FurnitureDims(**obj["dims"]))
    posed = furniture.seat.posed(obj["position"], obj["yaw_deg"])
    np.testing.assert_allclose(posed.center, seat["center"], atol=1e-6)
    assert abs(posed.facing_yaw_deg - seat["facing_yaw_deg"]) < 1e-6
    assert abs(seat["height"] - obj["dims"]["seat_height"]) < 1e-9
    # Seated frames: pelvis 4-10 cm above the seat top, over the seat, facing its way.
    seated = m.qpos[-1] if m.name.startswith(("sit_down", "seated")) else m.qpos[0]
    above = seated[2] - seat["height"]
    assert 0.04 <= above <= 0.10, above
    # On the centre (the sit target is above it), whatever the seat height:
    # high seats are sat on with the heels up or the feet hanging, not perched.
    assert np.linalg.norm(seated[:2] - np.array(seat["center"][:2])) <= 0.06 + 1e-9
    w, z = seated[3], seated[6]
    yaw = 2 * math.atan2(z, w)
    assert abs((yaw - math.radians(seat["facing_yaw_deg"]) + math.pi) % (2 * math.pi) - math.pi) < 0.15
    # (the seat's own frame: the near sit-downs stand their seat closer to the start)
    lay = G.seat_layout(seat["height"], centre=seat["center"][:2], facing=math.radians(seat["facing_yaw_deg"]))
    np.testing.assert_allclose(m.meta["seated_pelvis"], lay.to_world(lay.pelvis), atol=1e-6)


def test_sit_down_phases_look_like_sitting():
    m = Motion.load(CLIP_DIR / "sit_down_h042.npz")
    s = clip_stats(m)
    assert s["foot_slide"] < LIMITS["foot_slide"]
    seated_from = m.meta["phases"]["seated_from"]
    q = m.qpos
    # Before lowering it stands; seated it has hips and knees near 90 degrees.
    assert q[0, 2] > 0.85
    for side in ik.SIDES:
        hip = -math.degrees(q[seated_from:, _dof(f"{side}_hip_y")].mean())
        knee = math.degrees(q[seated_from:, _dof(f"{side}_knee")].mean())
        assert 65 < hip < 115 and 75 < knee < 115, (hip, knee)
    # The trunk leans forward while lowering (pelvis pitch + spine).
    abd = q[:seated_from, _dof("abdomen_y")]
    assert abd.max() > 0.15
    # It turned around: the clip starts facing +x and sits facing the seat's way (-x).
    assert abs(2 * math.atan2(q[-1, 6], q[-1, 3])) > 2.8


@pytest.mark.parametrize("name,turn", [("sit_down_h042_side_left", 1), ("sit_down_h042_side_right", -1)])
def test_side_sit_downs_arrive_along_the_front_and_turn_a_quarter(name, turn):
    m = Motion.load(CLIP_DIR / f"{name}.npz")
    q, seat = m.qpos, m.meta["seat"]
    # The seat faces across the walk (+x), from the side the character turns away from.
    assert abs(seat["facing_yaw_deg"] - turn * 90.0) < 1e-6
    assert np.sign(q[0, 1] - seat["center"][1]) == turn
    # It starts beside the seat (ahead of its front edge, level with it along x),
    # facing along the front, and ends seated having turned a quarter, not a half.
    assert abs(2 * math.atan2(q[0, 6], q[0, 3])) < 0.15
    assert abs(q[0, 0] - seat["center"][0]) < 0.6
    yaw_end = 2 * math.atan2(q[-1, 6], q[-1, 3])
    assert abs(yaw_end - turn * math.pi / 2) < 0.15
    heading = np.unwrap(2 * np.arctan2(q[:, 6], q[:, 3]))
    assert np.ptp(heading) < 0.6 * math.pi  # no extra half turn on the way


@pytest.mark.parametrize("name", ["get_up_h042", "get_up_h060"])
def test_get_up_has_weight_over_the_feet_at_seat_off(name):
    m = Motion.load(CLIP_DIR / f"{name}.npz")
    i = m.meta["phases"]["seat_off"]
    lay = G.sit_scene(m.meta["seat"]["height"])
    com = lay.to_seat(G.solver().com(m.qpos[i]))
    assert com[0] >= lay.foot_x + ik.HEEL_X  # centre of mass over the feet (seat frame)
    assert m.qpos[-1, 2] > 0.85  # it ends standing


def test_high_seat_feet_come_down_before_seat_off():
    """On the 0.60 m stool the seated feet hang; getting up slides forward until the
    soles are on the floor before the buttocks leave the seat."""
    m = Motion.load(CLIP_DIR / "get_up_h060.npz")
    lay = G.seat_layout(0.60)
    assert lay.foot_lift > 0 and lay.foot_pitch > 0
    bs_first, bs_off = lowest_point(m.qpos[[0, m.meta["phases"]["seat_off"]]])
    assert bs_first > 0.02 and bs_off < 0.005, (bs_first, bs_off)



def test_seated_frames_hold_on_their_seats_without_a_policy():
    """A seated idle frame aligned to training seats of every kind stays seated with
    its PD targets held (the old posture, pelvis tipped back, toppled backwards off
    6 of these 30 seats)."""
    from training.motions.build_library import seated_hold_drift
    from training.tasks.sit import align_to_seat, clips_for_seat, furniture_geoms_xml

    clips = [Motion.load(p) for p in sorted(CLIP_DIR.glob("seated_idle*.npz"))]
    drifts = []
    for kind in F.KINDS:
        for s in F.furniture_split("train", 10, kind=kind):
            f = s.build()
            qpos, _ = align_to_seat(clips_for_seat(clips, f.seat)[0], f.seat)
            drifts.append(seated_hold_drift(qpos[0], furniture_geoms_xml(f)))
    assert max(drifts) < 0.15, np.round(drifts, 2)


@pytest.mark.parametrize("name", ["sit_down_h042_around_left", "sit_down_h044_around_right"])
def test_around_sit_downs_start_behind_the_object_and_walk_round_it(name):
    m = Motion.load(CLIP_DIR / f"{name}.npz")
    assert not check_clip(m)
    seat = m.meta["seat"]
    yaw = math.radians(seat["facing_yaw_deg"])
    fwd = np.array([math.cos(yaw), math.sin(yaw)])
    left = np.array([-fwd[1], fwd[0]])
    rel = m.qpos[:, :2] - np.asarray(seat["center"][:2])
    x, y = rel @ fwd, rel @ left
    lo, hi = np.asarray(F.build_furniture(m.meta["object"]["kind"],
                                          F.FurnitureDims(**m.meta["object"]["dims"])).bounds())
    assert x[0] < lo[0] - 0.5  # starts behind the back
    # The walk never passes over the object's footprint (pelvis 0.3 m clear of it)
    # until it is in front of the seat.
    walking = np.arange(m.num_frames) < m.meta["phases"]["seated_from"] - 90
    over = (x > lo[0] - 0.3) & (x < hi[0] + 0.3) & (np.abs(y) < hi[1] + 0.3)
    assert not (over & walking & (x < hi[0])).any()
    # It comes round one side only, then ends seated facing the seat's way.
    side = np.sign(y[np.abs(y) > hi[1]])
    assert len(set(side.tolist())) == 1
    assert abs(x[-1]) < 0.15 and abs(y[-1]) < 0.1


def test_brisk_sit_downs_are_seated_sooner_and_pass_the_checks():
    """The brisk tempo's side sit-down (same two approach steps and quarter turn as
    the steady one) is on the seat at least 15 % sooner, and passes check_clip."""
    for h in ("h042", "h060"):
        brisk = Motion.load(CLIP_DIR / f"sit_down_{h}_side_brisk.npz")
        steady = Motion.load(CLIP_DIR / f"sit_down_{h}_side_left.npz")
        assert not check_clip(brisk)
        assert brisk.meta["phases"]["seated_from"] < 0.85 * steady.meta["phases"]["seated_from"]


def test_path_steps_shorten_in_a_tight_bend_so_the_feet_never_cross():
    """A right-angle corner of 0.3 m radius: each swinging ankle passes the stance
    ankle at least `ankle_gap` clear, the path turns at most `max_turn` past the
    stance foot per step, and the walk ends with the feet side by side at its end."""
    xy, yaw = G.filleted_path([[0.0, 0.0], [1.5, 0.0], [1.5, -1.5]], radius=0.3)
    start, steps = G.path_steps(xy, yaw, 0.5)
    placed = dict(start)
    for st in steps:
        other = "left" if st.side == "right" else "right"
        gap = G._segment_distance(np.array(placed[other][:2]), np.array(placed[st.side][:2]),
                                  np.array([st.x, st.y]))
        assert gap >= 0.15 - 1e-9 or st is steps[-1]
        placed[st.side] = (st.x, st.y, st.yaw)
    assert abs(steps[-1].yaw - steps[-2].yaw) < 1e-6 and abs(steps[-1].yaw + math.pi / 2) < 0.02
    mid = 0.5 * (np.array(placed["left"][:2]) + np.array(placed["right"][:2]))
    assert np.linalg.norm(mid - [1.5, -1.5]) < 0.02
