"""The reference motion library used for reference state init and as the
discriminator's demonstrations."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from simulation import observations as O
from simulation.motion import Motion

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

    def sample_frames(self, rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(clip index, frame index) of n random frames, clips weighted by duration."""
        clip = rng.choice(len(self.motions), size=n, p=self.weights)
        frames = np.array([rng.integers(0, self.motions[c].num_frames - 1) for c in clip], dtype=np.int64)
        return clip, frames

    def states(self, clip: np.ndarray, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        qpos = np.stack([self.motions[c].qpos[f] for c, f in zip(clip, frames)])
        qvel = np.stack([self._qvel[c][f] for c, f in zip(clip, frames)])
        return qpos, qvel

    def sample_states(self, rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Random frames (qpos (n,35), qvel (n,34)) for reference state init."""
        return self.states(*self.sample_frames(rng, n))

    def amp_transitions(self) -> np.ndarray:
        """Every consecutive frame pair of every clip as discriminator input (M, 2*81)."""
        out = []
        for m, qv in zip(self.motions, self._qvel):
            feats = O.amp_frame(O.body_states(m.qpos, qv), m.qpos, qv)
            out.append(np.concatenate([feats[:-1], feats[1:]], axis=1))
        return np.concatenate(out, axis=0)
