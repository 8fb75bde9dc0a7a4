"""What gives a policy's motion away: the held-out style score (training.style_score,
the same fixed classifier recipe) on one group of transition features at a time.

    python -m training.analysis.style_features follow [--model models/follow.onnx] [--trials 128]
        [--phase all|seated|on_foot] [--json]

A group whose AUC alone is near the full score is where the policy differs from the
reference clips; one near 0.5 carries nothing the classifier can use. `--phase`
keeps only seated transitions (a root below skating_phases.SEATED_ROOT_M and slower
than its SEATED_SPEED) or only the others, on both sides, so a policy that spends
more of its time seated than the clips do is not told apart by that alone. Beside
the groups, per joint: the mean |rate| and the angle's spread on each side (a joint
the clips hold still and the policy moves is told apart by itself); and the on-foot
root: sideways and backwards speed in the heading frame and pelvis tilt, percentiles
on each side (what training.tasks.common's sideways_travel_term and pelvis_tilt_term
penalise).
"""
from __future__ import annotations

import json

import numpy as np

from simulation import humanoid as H
from training.analysis.skating_phases import SEATED_ROOT_M, SEATED_SPEED
from training.tasks.common import ON_FOOT_ROOT_M

PHASES = ("all", "seated", "on_foot")

def feature_groups() -> dict[str, np.ndarray]:
    """Column indices of training.style_score.transition_features by what they describe."""
    joints = 10 + np.arange(H.NUM_DOF)
    rates = 10 + H.NUM_DOF + np.arange(H.NUM_DOF)
    by_part: dict[str, list[int]] = {}
    for j, name in enumerate(H.JOINT_NAMES):
        part = name.rsplit("_", 1)[0] if name.endswith(("_x", "_y", "_z")) else name
        side = part.replace("left_", "").replace("right_", "")
        by_part.setdefault(side, []).append(j)
    groups = {"root height": np.array([0]), "root tilt (up axis)": np.arange(1, 4),
              "root linear velocity": np.arange(4, 7), "root angular velocity": np.arange(7, 10),
              "joint angles": joints, "joint rates": rates}
    upper = [j for j, name in enumerate(H.JOINT_NAMES) if name.startswith(("abdomen", "neck")) or
             "shoulder" in name or "elbow" in name]
    legs = [j for j in range(H.NUM_DOF) if j not in upper]
    groups["upper body: angles and rates"] = np.concatenate([joints[upper], rates[upper]])
    groups["legs: angles and rates"] = np.concatenate([joints[legs], rates[legs]])
    for part, idx in by_part.items():
        groups[f"{part}: angles and rates"] = np.concatenate([joints[idx], rates[idx]])
    return groups


def seated_rows(features: np.ndarray) -> np.ndarray:
    """Which transitions (training.style_score.transition_features rows) are seated."""
    return (features[:, 0] < SEATED_ROOT_M) & (np.linalg.norm(features[:, 4:6], axis=1) < SEATED_SPEED)


def in_phase(features: np.ndarray, phase: str) -> np.ndarray:
    if phase == "all":
        return features
    seated = seated_rows(features)
    return features[seated if phase == "seated" else ~seated]


def joint_table(reference: np.ndarray, policy: np.ndarray) -> dict[str, dict[str, float]]:
    """Per joint, each side's mean |rate| (rad/s) and angle std (rad)."""
    out = {}
    for j, name in enumerate(H.JOINT_NAMES):
        a, r = 10 + j, 10 + H.NUM_DOF + j
        out[name] = {"rate_reference": round(float(np.abs(reference[:, r]).mean()), 4),
                     "rate_policy": round(float(np.abs(policy[:, r]).mean()), 4),
                     "angle_std_reference": round(float(reference[:, a].std()), 4),
                     "angle_std_policy": round(float(policy[:, a].std()), 4)}
    return out


def root_motion_table(features: np.ndarray) -> dict[str, list[float]]:
    """Percentiles 50 / 90 / 99 of the on-foot root's sideways and backwards speed
    (m/s, heading frame) and, with the root above ON_FOOT_ROOT_M, its tilt (degrees)."""
    on_foot = features[~seated_rows(features)]
    upright = on_foot[on_foot[:, 0] > ON_FOOT_ROOT_M]
    pct = lambda x: [round(float(v), 3) for v in np.percentile(x, [50, 90, 99])] if len(x) else None
    return {"sideways_mps": pct(np.abs(on_foot[:, 5])), "backwards_mps": pct(np.maximum(-on_foot[:, 4], 0.0)),
            "tilt_deg": pct(np.degrees(np.arccos(np.clip(upright[:, 3], -1.0, 1.0))))}


def main(argv: list[str] | None = None) -> int:
    from training.evaluate import analysis_parser, rollouts_beside_reference
    from training.style_score import STYLE_SEED, classifier_auc, style_datasets

    parser = analysis_parser(__doc__.split("\n\n")[0])
    parser.add_argument("--phase", choices=PHASES, default="all")
    a = parser.parse_args(argv)
    result, clips = rollouts_beside_reference(a.task, a.model, a.trials, a.seed, a.seated_db)
    seqs = result["sequences"]
    ref_train, pol_train, ref_test, pol_test = style_datasets([m.qpos for m in clips], seqs, H.CONTROL_DT,
                                                                np.random.default_rng(STYLE_SEED))
    root = {"reference": root_motion_table(np.concatenate([ref_train, ref_test])),
            "policy": root_motion_table(np.concatenate([pol_train, pol_test]))}
    shares = {"seated_share_reference": round(float(seated_rows(np.concatenate([ref_train, ref_test])).mean()), 4),
              "seated_share_policy": round(float(seated_rows(np.concatenate([pol_train, pol_test])).mean()), 4)}
    ref_train, pol_train, ref_test, pol_test = (in_phase(x, a.phase) for x in (ref_train, pol_train, ref_test, pol_test))
    rows = {"all features": round(classifier_auc(ref_train, pol_train, ref_test, pol_test), 4)}
    for name, cols in feature_groups().items():
        rows[name] = round(classifier_auc(ref_train[:, cols], pol_train[:, cols], ref_test[:, cols],
                                          pol_test[:, cols]), 4)
        if not a.json:
            print(f"{name:32s} {rows[name]:.3f}", flush=True)
    joints = joint_table(np.concatenate([ref_train, ref_test]), np.concatenate([pol_train, pol_test]))
    if not a.json:
        print(f"{'joint':18s} {'|rate| ref / policy':>22s} {'angle std ref / policy':>24s}")
        for name, j in joints.items():
            print(f"{name:18s} {j['rate_reference']:10.3f} / {j['rate_policy']:<9.3f} "
                  f"{j['angle_std_reference']:11.3f} / {j['angle_std_policy']:<9.3f}")
        for key in root["reference"]:
            print(f"on foot, {key} (p50 / p90 / p99): reference {root['reference'][key]}, policy {root['policy'][key]}")
    print(json.dumps({"task": a.task, "trials": a.trials, "phase": a.phase, **shares, "on_foot_root": root,
                      "style_auc_by_feature_group": rows, "joints": joints}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
