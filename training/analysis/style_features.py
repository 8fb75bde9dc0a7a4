"""What gives a policy's motion away: the held-out style score (training.style_score,
the same fixed classifier recipe) on one group of transition features at a time.

    python -m training.analysis.style_features follow [--model models/follow.onnx] [--trials 128] [--json]

A group whose AUC alone is near the full score is where the policy differs from the
reference clips; one near 0.5 carries nothing the classifier can use.
"""
from __future__ import annotations

import json

import numpy as np

from simulation import humanoid as H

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
    for part, idx in by_part.items():
        groups[f"{part}: angles and rates"] = np.concatenate([joints[idx], rates[idx]])
    return groups


def main(argv: list[str] | None = None) -> int:
    from training.evaluate import analysis_parser, rollouts_beside_reference
    from training.style_score import STYLE_SEED, classifier_auc, style_datasets

    a = analysis_parser(__doc__.split("\n\n")[0]).parse_args(argv)
    result, clips = rollouts_beside_reference(a.task, a.model, a.trials, a.seed, a.seated_db)
    seqs = result["sequences"]
    ref_train, pol_train, ref_test, pol_test = style_datasets([m.qpos for m in clips], seqs, H.CONTROL_DT,
                                                                np.random.default_rng(STYLE_SEED))
    rows = {"all features": round(classifier_auc(ref_train, pol_train, ref_test, pol_test), 4)}
    for name, cols in feature_groups().items():
        rows[name] = round(classifier_auc(ref_train[:, cols], pol_train[:, cols], ref_test[:, cols],
                                          pol_test[:, cols]), 4)
        if not a.json:
            print(f"{name:32s} {rows[name]:.3f}", flush=True)
    print(json.dumps({"task": a.task, "trials": a.trials, "style_auc_by_feature_group": rows}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
