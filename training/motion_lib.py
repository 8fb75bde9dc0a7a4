"""The reference motion library used for reference state init and as the
discriminator's demonstrations."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from services import observations as O
from services.motion import Motion

CLIP_DIR = Path(__file__).parent / "motions" / "clips"


class MotionLibrary:
    def __init__(self, motions: list[Motion], weights: list[float] | None = None):
        if not motions:
            raise ValueError("empty motion library")
        self.motions = motions
        w = np.asarray(weights if weights is not None else [m.duration for m in motions], float)
        self.weights = w / w.sum()
        self._qvel = [m.qvel() for m in motions]

    @staticmethod
    def from_dir(names: list[str] | None = None, clip_dir: Path = CLIP_DIR,
                 tags: tuple[str, ...] | None = None) -> "MotionLibrary":
        motions = [Motion.load(p) for p in sorted(clip_dir.glob("*.npz"))]
        if names is not None:
            motions = [m for m in motions if m.name in names]
        if tags is not None:
            motions = [m for m in motions if set(tags) & set(m.tags)]
        return MotionLibrary(motions)

    def sample_states(self, rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Random frames (qpos (n,35), qvel (n,34)) for reference state init."""
        clip = rng.choice(len(self.motions), size=n, p=self.weights)
        qpos = np.empty((n, self.motions[0].qpos.shape[1]))
        qvel = np.empty((n, self._qvel[0].shape[1]))
        for i, c in enumerate(clip):
            f = rng.integers(0, self.motions[c].num_frames - 1)
            qpos[i] = self.motions[c].qpos[f]
            qvel[i] = self._qvel[c][f]
        return qpos, qvel

    def amp_transitions(self) -> np.ndarray:
        """Every consecutive frame pair of every clip as discriminator input (M, 2*81)."""
        out = []
        for m, qv in zip(self.motions, self._qvel):
            feats = O.amp_frame(O.body_states(m.qpos, qv), m.qpos, qv)
            out.append(np.concatenate([feats[:-1], feats[1:]], axis=1))
        return np.concatenate(out, axis=0)
