"""Look at a clip as its user would: a contact sheet of frames of a service clip in
its own scene (the furniture as the worker built it), the camera fixed on a point.

    python -m training.analysis.clip_sheet SCENE.json CLIP.npz --out sheet.png \
        [--start 0] [--end END] [--every 0.5] [--look-at X Y] [--azimuth 120] [--columns 6]

Frames from --start to --end seconds, one every --every seconds; the camera looks
at --look-at (default: the character's mean position over those frames).
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np


def main(argv=None) -> int:
    from services.schemas import Scene
    from simulation.clip import Clip
    from simulation.render import contact_sheet, render_frames, save_png
    from simulation.scene_model import build_scene_model

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scene")
    p.add_argument("clip")
    p.add_argument("--out", required=True)
    p.add_argument("--start", type=float, default=0.0)
    p.add_argument("--end", type=float, default=None)
    p.add_argument("--every", type=float, default=0.5)
    p.add_argument("--look-at", type=float, nargs=2, default=None, metavar=("X", "Y"))
    p.add_argument("--azimuth", type=float, default=120.0)
    p.add_argument("--distance", type=float, default=3.2)
    p.add_argument("--columns", type=int, default=6)
    a = p.parse_args(argv)

    scene = Scene.model_validate(json.loads(Path(a.scene).read_text()))
    clip = Clip.from_npz_bytes(Path(a.clip).read_bytes())
    sm = build_scene_model(scene)
    fps = clip.fps
    end = a.end if a.end is not None else clip.num_frames / fps
    frames = np.arange(int(round(a.start * fps)), min(clip.num_frames, int(round(end * fps)) + 1),
                       max(1, int(round(a.every * fps))))
    qpos = clip.qpos[frames]
    full = np.tile(sm.model.qpos0, (len(qpos), 1))
    full[:, :qpos.shape[1]] = qpos
    look = (np.array([*a.look_at, 0.8]) if a.look_at is not None
            else np.array([*qpos[:, :2].mean(axis=0), 0.8]))
    images = render_frames(sm.model, full, distance=a.distance, azimuth=a.azimuth, lookat=look)
    save_png(contact_sheet(images, a.columns), a.out)
    print(f"{len(images)} frames ({frames[0] / fps:.1f}-{frames[-1] / fps:.1f} s) -> {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
