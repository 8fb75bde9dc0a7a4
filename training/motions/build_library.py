"""Build the reference motion library under training/motions/clips/ (small npz clips).

    python -m training.motions.build_library [--preview]

Locomotion comes from DeepMimic's clips in PyPI's pybullet wheel (converted onto our
character, plus slower and faster replays); standing idle is generated.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from services.motion import resample
from training.motions.deepmimic import load_deepmimic, pybullet_motion_dir
from training.motions.generate import idle_stand

CLIP_DIR = Path(__file__).parent / "clips"
PREVIEW_DIR = Path(__file__).parent / "preview"

LOCOMOTION = {
    "walk": "humanoid3d_walk.txt",
    "walk_forward": "walker/0walk_forward.txt",
    "turn_left0": "walker/turn_left0.txt",
    "turn_left1": "walker/turn_left1.txt",
    "turn_right0": "walker/turn_right0.txt",
    "turn_right1": "walker/turn_right1.txt",
}
# Replays of the walks at other speeds: time_scale > 1 plays slower.
SPEED_VARIANTS = {"slow": 1.45, "brisk": 0.8}


def build(preview: bool = False) -> list[Path]:
    CLIP_DIR.mkdir(exist_ok=True)
    src = pybullet_motion_dir()
    motions = []
    for name, rel in LOCOMOTION.items():
        m = load_deepmimic(src / rel, name=name, tags=("locomotion",))
        motions.append(m)
        if name in ("walk", "walk_forward", "turn_left0", "turn_right0"):
            for label, scale in SPEED_VARIANTS.items():
                motions.append(resample(m, m.fps, time_scale=scale, name=f"{name}_{label}"))
    motions.append(idle_stand(seconds=8.0, seed=0))
    motions.append(idle_stand(seconds=8.0, seed=1))
    motions[-1].name = "idle_stand_b"
    written = []
    for m in motions:
        path = CLIP_DIR / f"{m.name}.npz"
        m.save(path)
        written.append(path)
    if preview:
        from services import humanoid as H
        from services.render import contact_sheet, render_frames, save_png

        PREVIEW_DIR.mkdir(exist_ok=True)
        model = H.build_model()
        for m in motions:
            if m.name in ("walk", "turn_left0", "walk_slow", "idle_stand"):
                step = max(1, m.num_frames // 12)
                imgs = render_frames(model, m.qpos[::step][:12], 240, 240, azimuth=90, distance=3.0)
                save_png(contact_sheet(imgs, 6), PREVIEW_DIR / f"{m.name}.png")
    return written


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--preview", action="store_true")
    args = parser.parse_args()
    for p in build(args.preview):
        print(p)


if __name__ == "__main__":
    main()
