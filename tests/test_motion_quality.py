"""simulation.motion_quality: each figure on motions whose answer is known."""
import numpy as np
import pytest

from simulation import humanoid as H
from simulation import motion_quality as MQ
from simulation import observations as O

DT = H.CONTROL_DT


def _standing(frames: int) -> np.ndarray:
    """The standing pose, feet on the floor (its lowest foot corner at z = 0)."""
    q = np.repeat(H.standing_qpos()[None], frames, axis=0)
    bs = O.body_states(q[:1], np.zeros((1, H.QVEL_SIZE)))
    low = MQ.foot_corner_positions(bs)[..., 2].min()
    q[:, 2] -= low
    return q


def test_a_planted_stance_does_not_skate_and_touches_the_floor():
    m = MQ.motion_quality([_standing(60)], DT)
    assert m["contact_pairs"] > 0 and m["skating_ratio"] == 0.0 and m["slide_median_mps"] == 0.0
    assert m["penetration_max_m"] == 0.0 and m["float_share"] == 0.0 and m["jerk_mean_mps3"] == 0.0


def test_gliding_on_the_floor_skates_at_its_speed():
    q = _standing(60)
    q[:, 0] += 0.3 * DT * np.arange(60)  # the whole body glides at 0.3 m/s, feet on the floor
    m = MQ.motion_quality([q], DT)
    assert m["skating_ratio"] == 1.0 and m["slide_median_mps"] == pytest.approx(0.3, abs=1e-6)
    assert m["jerk_mean_mps3"] == pytest.approx(0.0, abs=1e-6)  # constant velocity: no jerk
    slow = _standing(60)
    slow[:, 0] += 0.05 * DT * np.arange(60)  # slower than the 0.1 m/s threshold: slides, not skating
    m = MQ.motion_quality([slow], DT)
    assert m["skating_ratio"] == 0.0 and m["slide_median_mps"] == pytest.approx(0.05, abs=1e-6)


def test_lifted_and_sunk_bodies_float_and_penetrate():
    up = _standing(30)
    up[10:20, 2] += 0.1  # a third of the frames 10 cm up: no contact pairs there
    m = MQ.motion_quality([up], DT)
    assert m["float_share"] == pytest.approx(10 / 30, abs=1e-4) and m["contact_pairs"] < 2 * 29
    down = _standing(30)
    down[5, 2] -= 0.04
    m = MQ.motion_quality([down], DT)
    assert m["penetration_max_m"] == pytest.approx(0.04, abs=1e-6)
    assert m["jerk_mean_mps3"] > 0.0  # the one-frame dip is jerky


def test_sequences_pool_their_contact_pairs():
    glide = _standing(31)
    glide[:, 0] += 0.3 * DT * np.arange(31)
    m = MQ.motion_quality([_standing(31), glide], DT)
    assert m["frames"] == 62 and m["skating_ratio"] == pytest.approx(0.5, abs=1e-4)


def test_the_reference_walks_step_like_walks():
    from training.motion_lib import MotionLibrary

    clips = MotionLibrary.from_dir(tags=("locomotion",)).motions
    m = MQ.motion_quality([c.qpos for c in clips], 1.0 / clips[0].fps, walking=True)
    assert m["skating_ratio"] < 0.05 and m["slide_median_mps"] < 0.02
    assert 1.2 < m["cadence_steps_per_s"] < 2.5 and 0.35 < m["step_length_m"] < 0.9
    assert 0.5 < m["walk_speed_mps"] < 1.8
    still = MQ.motion_quality([_standing(90)], DT, walking=True)
    assert still["walk_speed_mps"] is None and still["cadence_steps_per_s"] is None


def test_the_eval_recorder_keeps_each_trial_until_it_ends():
    from training.evaluate import TrialRecorder

    rec = TrialRecorder(np.zeros((3, H.QPOS_SIZE)), steps=5)
    for k in range(5):
        live = np.array([True, k < 2, False])
        rec.add(np.full((3, H.QPOS_SIZE), k + 1.0), live)
    lengths = [len(s) for s in rec.sequences()]
    assert lengths == [6, 3, 1]
    assert rec.sequences()[1][-1, 0] == 2.0  # the reset state after the end is not in it


def test_style_score_recipe_reads_half_for_the_same_motion_and_one_for_another():
    pytest.importorskip("torch")
    from training.style_score import classifier_auc, roc_auc, transition_features

    assert roc_auc(np.array([2.0, 3.0]), np.array([0.0, 1.0])) == 1.0
    assert roc_auc(np.array([1.0]), np.array([1.0])) == 0.5
    glide = _standing(40)
    glide[:, 0] += 0.7 * DT * np.arange(40)
    f = transition_features(glide, DT)
    assert f.shape == (39, 66)
    np.testing.assert_allclose(f[:, 4:7], np.tile([0.7, 0.0, 0.0], (39, 1)), atol=1e-6)  # heading-frame velocity
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(2000, 66)), rng.normal(size=(2000, 66))
    assert abs(classifier_auc(a[:1000], b[:1000], a[1000:], b[1000:]) - 0.5) < 0.06
    shifted = b + np.r_[1.5, np.zeros(65)]
    assert classifier_auc(a[:1000], shifted[:1000], a[1000:], shifted[1000:]) > 0.8


def test_skating_phases_split_the_same_contact_pairs_by_what_the_body_does():
    from training.analysis.skating_phases import skating_phases

    still = _standing(40)
    glide = _standing(40)
    glide[:, 0] += 0.5 * DT * np.arange(40)  # a walking-speed glide on flat feet: every pair skates
    table = skating_phases([still, glide], DT)
    assert table["skating_ratio"] == MQ.motion_quality([still, glide], DT)["skating_ratio"] == 0.5
    assert table["walking"] == {"share_of_pairs": 0.5, "skating_within": 1.0, "share_of_skating": 1.0}
    assert table["still"]["skating_within"] == 0.0 and table["turning in place"]["share_of_pairs"] == 0.0
    assert table["foot flat"]["share_of_pairs"] == 1.0
    assert table["on foot"]["share_of_pairs"] == 1.0 and table["seated"]["share_of_pairs"] == 0.0
    assert table["both_feet_off"] == {"seated": None, "on foot": 0.0}
    low = _standing(40)
    low[:, 2] -= 0.3  # a root at a seated height, still: seated frames (feet on, here under, the floor)
    lifted = _standing(40)
    lifted[:, 2] += 0.03  # standing 3 cm up: both feet off the floor
    table = skating_phases([low, lifted], DT)
    assert table["seated"]["share_of_pairs"] == 1.0  # the lifted feet make no pairs
    assert table["both_feet_off"] == {"seated": 0.0, "on foot": 1.0}


def test_style_features_split_by_phase_and_table_each_joint():
    from training.analysis.style_features import in_phase, joint_table, seated_rows
    from training.style_score import transition_features

    walk = _standing(40)
    walk[:, 0] += 0.8 * DT * np.arange(40)
    seated = _standing(40)
    seated[:, 2] -= 0.3
    features = transition_features(np.concatenate([walk, seated]), DT)
    assert seated_rows(features).sum() == 39  # the pair across the two clips moves 0.3 m down: not seated
    assert len(in_phase(features, "seated")) == 39 and len(in_phase(features, "on_foot")) == 40
    assert len(in_phase(features, "all")) == 79
    wobble = seated.copy()
    neck = 7 + H.JOINT_NAMES.index("neck_x")
    wobble[:, neck] = 0.05 * np.sin(np.arange(40))  # a neck the still clip holds fixed
    table = joint_table(transition_features(seated, DT), transition_features(wobble, DT))
    assert table["neck_x"]["rate_reference"] == 0.0 and table["neck_x"]["rate_policy"] > 0.5
    assert table["neck_x"]["angle_std_policy"] > 0.03 and table["left_knee"]["rate_policy"] == 0.0


def test_style_features_root_table_reads_sideways_travel_and_tilt():
    from training.analysis.style_features import root_motion_table
    from training.style_score import transition_features

    strafe = _standing(40)
    strafe[:, 1] -= 0.6 * DT * np.arange(40)  # 0.6 m/s to the right of its heading
    table = root_motion_table(transition_features(strafe, DT))
    np.testing.assert_allclose(table["sideways_mps"], [0.6] * 3, atol=1e-6)
    assert table["backwards_mps"] == [0.0] * 3 and max(table["tilt_deg"]) < 1e-3
