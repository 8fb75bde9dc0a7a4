"""A held-out style score: can a fresh classifier tell the policy's motion from the
reference clips?

    interscene eval style follow|sit|getup [--trials 1024] [--seed 11] [--json]

Runs the task's eval (the same held-out trials as `interscene eval TASK`), then
trains a classifier with a fixed recipe, never the training discriminator, to tell
reference transitions from policy transitions, and reports its ROC AUC on held-out
data: 0.5 means indistinguishable, 1.0 always told apart.

Recipe (fixed; its own seed):
- features of each transition (frame t -> t+1, both from positions only, so clips
  and rollouts are measured alike): root height, the up axis in the root frame,
  the root's linear velocity in the heading frame and angular velocity in the root
  frame (finite differences), the 28 joint angles and their rates: 66 numbers;
- the task's reference clips split in halves by clip (train / test), the policy's
  trials by trial index (even: train, odd: test); at most `MAX_PER_CLASS`
  transitions of each class in training, drawn evenly;
- an MLP 66-128-128-1 (SiLU), inputs standardised by the training set's mean and
  std, binary cross-entropy, Adam (lr 1e-3, weight decay 1e-4), `EPOCHS` epochs of
  minibatches of 512;
- the same recipe on the reference clips alone, each transition given a random
  label (`reference_split_auc`): what the score reads when there is nothing to
  tell apart (about 0.5).
"""
from __future__ import annotations

import json

import numpy as np

from simulation import humanoid as H
from simulation import observations as O

STYLE_SEED = 20261219
MAX_PER_CLASS = 40_000
EPOCHS = 20
FEATURE_DIM = 66


def transition_features(qpos: np.ndarray, dt: float) -> np.ndarray:
    """(T-1, 66) features of each consecutive frame pair of one qpos sequence."""
    qpos = np.asarray(qpos, dtype=np.float64)
    if len(qpos) < 2:
        return np.zeros((0, FEATURE_DIM))
    rot = O.quat_to_mat(qpos[:, 3:7])  # (T, 3, 3) root frame in world
    up_local = rot[:-1, 2, :]  # world z in the root frame: rows of R are the world axes in it
    hinv = O.yaw_matrix_inv(O.heading_yaw(rot[:-1]))
    lin = np.einsum("tij,tj->ti", hinv, (qpos[1:, :3] - qpos[:-1, :3]) / dt)
    rel = np.einsum("tji,tjk->tik", rot[:-1], rot[1:])  # R_t^T R_{t+1}
    angle_axis = 0.5 * np.stack([rel[:, 2, 1] - rel[:, 1, 2], rel[:, 0, 2] - rel[:, 2, 0],
                                 rel[:, 1, 0] - rel[:, 0, 1]], axis=1)  # small-angle rotation vector
    joints = qpos[:-1, 7:]
    rates = (qpos[1:, 7:] - qpos[:-1, 7:]) / dt
    return np.concatenate([qpos[:-1, 2:3], up_local, lin, angle_axis / dt, joints, rates], axis=1)


def roc_auc(score_pos: np.ndarray, score_neg: np.ndarray) -> float:
    """Probability that a positive scores above a negative (ties count half)."""
    from scipy.stats import rankdata

    ranks = rankdata(np.concatenate([score_pos, score_neg]))
    n_pos, n_neg = len(score_pos), len(score_neg)
    return float((ranks[:n_pos].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def _features(sequences: list[np.ndarray], dt: float) -> np.ndarray:
    parts = [transition_features(q, dt) for q in sequences]
    parts = [p for p in parts if len(p)]
    return np.concatenate(parts) if parts else np.zeros((0, FEATURE_DIM))


def _even_draw(x: np.ndarray, n: int) -> np.ndarray:
    if len(x) <= n:
        return x
    return x[np.linspace(0, len(x) - 1, n).astype(np.int64)]


def classifier_auc(pos_train: np.ndarray, neg_train: np.ndarray, pos_test: np.ndarray,
                   neg_test: np.ndarray, seed: int = STYLE_SEED) -> float:
    """The recipe's test AUC for telling `pos` (label 1) from `neg` (label 0)."""
    import torch
    from torch import nn

    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    pos_train, neg_train = _even_draw(pos_train, MAX_PER_CLASS), _even_draw(neg_train, MAX_PER_CLASS)
    x = np.concatenate([pos_train, neg_train])
    y = np.concatenate([np.ones(len(pos_train)), np.zeros(len(neg_train))])
    mean, std = x.mean(0), np.maximum(x.std(0), 1e-3)
    xt = torch.as_tensor((x - mean) / std, dtype=torch.float32)
    yt = torch.as_tensor(y, dtype=torch.float32)
    # Each class weighs half of the loss, whatever the counts.
    w = torch.as_tensor(np.where(y == 1, 0.5 / len(pos_train), 0.5 / len(neg_train)) * len(y), dtype=torch.float32)
    net = nn.Sequential(nn.Linear(x.shape[1], 128), nn.SiLU(), nn.Linear(128, 128), nn.SiLU(), nn.Linear(128, 1))
    opt = torch.optim.Adam(net.parameters(), lr=1e-3, weight_decay=1e-4)
    for _ in range(EPOCHS):
        order = torch.as_tensor(rng.permutation(len(y)))
        for k in range(0, len(y), 512):
            idx = order[k:k + 512]
            loss = (nn.functional.binary_cross_entropy_with_logits(net(xt[idx]).squeeze(-1), yt[idx],
                                                                   reduction="none") * w[idx]).mean()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
    with torch.no_grad():
        score = lambda a: net(torch.as_tensor((a - mean) / std, dtype=torch.float32)).squeeze(-1).numpy()
        return roc_auc(score(pos_test), score(neg_test))


def style_datasets(reference: list[np.ndarray], policy: list[np.ndarray], dt: float,
                   rng: np.random.Generator):
    """The recipe's split into transition features: (reference train, policy train,
    reference test, policy test); the reference by clip (a permutation drawn from
    `rng`), the policy by trial."""
    order = rng.permutation(len(reference))
    half = max(1, len(reference) // 2)
    return (_features([reference[i] for i in order[:half]], dt), _features(policy[0::2], dt),
            _features([reference[i] for i in order[half:]], dt), _features(policy[1::2], dt))


def style_auc(reference: list[np.ndarray], policy: list[np.ndarray], dt: float, seed: int = STYLE_SEED) -> dict:
    """Reference clips vs policy trials (both qpos sequences at `dt`), by the recipe."""
    rng = np.random.default_rng(seed)
    ref_train, pol_train, ref_test, pol_test = style_datasets(reference, policy, dt, rng)
    auc = classifier_auc(ref_train, pol_train, ref_test, pol_test, seed)
    # The same recipe with nothing to find: the reference split by a coin per transition.
    coin_train, coin_test = rng.random(len(ref_train)) < 0.5, rng.random(len(ref_test)) < 0.5
    split_auc = classifier_auc(ref_train[coin_train], ref_train[~coin_train],
                               ref_test[coin_test], ref_test[~coin_test], seed)
    return {"style_auc": round(auc, 4), "reference_split_auc": round(split_auc, 4),
            "reference_transitions": int(len(ref_train) + len(ref_test)),
            "policy_transitions": int(len(pol_train) + len(pol_test))}


def style_cli(task: str, policy_path, trials: int = 1024, seed: int = 11, as_json: bool = False,
              seated_db: str | None = None) -> int:
    import time

    from training.evaluate import rollouts_beside_reference

    t0 = time.time()
    result, clips = rollouts_beside_reference(task, policy_path, trials, seed, seated_db)
    if any(abs(1.0 / c.fps - H.CONTROL_DT) > 1e-6 for c in clips):
        raise SystemExit("the reference clips are not at the control rate: resample them first")
    out = {"task": task, "trials": trials, "seed": seed,
           **style_auc([c.qpos for c in clips], result["sequences"], H.CONTROL_DT),
           "success_rate": result["success_rate"], "wall_s": round(time.time() - t0, 1)}
    if not as_json:
        for k, v in out.items():
            print(f"{k:>22}: {v}")
    print(json.dumps(out))
    return 0
