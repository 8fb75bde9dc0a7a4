"""Files of simulated character states that tasks start episodes from.

- seated-pose databases (training/seated_poses.py writes them): per training object,
  the sit policy's settled seated states, the get-up task's starts;
- hand-over databases (training/handover_states.py writes them): the states where
  the get-up hands over to the walker, the follow task's walk-away starts.

Kept apart from the scripts that make them, which run policies through the evals,
so the tasks can read them without importing the evals.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np


def save_seated_database(db: dict[int, tuple[np.ndarray, np.ndarray]], path: Path) -> None:
    arrays = {}
    for o, (q, v) in db.items():
        arrays[f"qpos_{o}"] = q.astype(np.float32)
        arrays[f"qvel_{o}"] = v.astype(np.float32)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)


def load_seated_database(path: Path) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """object index -> (qpos (n, 35), qvel (n, 34)) of its seated states."""
    with np.load(path) as z:
        objs = sorted({int(k.split("_")[1]) for k in z.files})
        return {o: (z[f"qpos_{o}"].astype(np.float64), z[f"qvel_{o}"].astype(np.float64)) for o in objs}


def load_handover_states(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(qpos (n, 35), qvel (n, 34)) of the hand-over states."""
    with np.load(path) as z:
        return z["qpos"], z["qvel"]
