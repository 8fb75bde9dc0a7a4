"""When in each step of the service's clips the feet skate: by step and time into it.

    python -m training.analysis.step_skating SCENE.json INSTRUCTION.json [--seeds 6] [--json]

Runs the seeds through the worker's pipeline (training.variety.run_seeds, the
shipped policies) and splits every step's frames by the time since the step began
(WINDOWS_S), pooled per step kind (a pause on a seat is the sit policy's, a
standing one the follow policy's: training.variety.STEP_GROUPS). Each cell is the
skating figure of simulation.motion_quality over those frames. A hand-over from one
policy to the next shows as skating in a step's first window only.
"""
from __future__ import annotations

import argparse
import json

import numpy as np

WINDOWS_S = (0.0, 0.27, 0.53, 1.03, 2.03, 3.03, None)  # window edges, s (None: the step's end)


def step_windows(clips) -> dict:
    """{group: [(window label, motion figures)]} over the clips' steps."""
    from simulation.motion_quality import motion_quality
    from training.variety import STEP_GROUPS

    group_of = {member: group for group, members in STEP_GROUPS.items() for member in members}
    segments: dict[str, dict[str, list]] = {}
    for clip in clips:
        fps = clip.fps
        for s in clip.steps:
            group = group_of.get((s["kind"], s["policy"]))
            q = clip.qpos[clip.step_index == s["index"]]
            if group is None or len(q) < 2:
                continue
            for a, b in zip(WINDOWS_S[:-1], WINDOWS_S[1:]):
                i0, i1 = int(round(a * fps)), (len(q) if b is None else int(round(b * fps)) + 1)
                label = f"{a:.2f}-{b:.2f} s" if b is not None else f"{a:.2f} s-end"
                if i1 - i0 > 1 and i0 < len(q):
                    segments.setdefault(group, {}).setdefault(label, []).append(q[i0:i1])
    fps = clips[0].fps if clips else 30.0
    return {g: [(w, motion_quality(segs, 1.0 / fps)) for w, segs in wins.items()] for g, wins in segments.items()}


def main(argv: list[str] | None = None) -> int:
    from services.schemas import Instruction, Scene
    from training.variety import run_seeds

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scene")
    p.add_argument("instruction")
    p.add_argument("--seeds", type=int, default=6)
    p.add_argument("--models", default="models")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    scene = Scene.model_validate_json(open(a.scene).read())
    instruction = Instruction.model_validate_json(open(a.instruction).read())
    runs = run_seeds(scene, instruction, range(a.seeds), models_dir=a.models)
    table = step_windows([clip for clip, _, _ in runs.values()])
    ok = sum(bool(m.get("success")) for _, m, _ in runs.values())
    if a.json:
        print(json.dumps({"seeds": a.seeds, "succeeded": ok,
                          "windows": {g: [{"window": w, **{k: f[k] for k in ("contact_pairs", "skating_ratio",
                                                                              "slide_median_mps")}}
                                          for w, f in rows] for g, rows in table.items()}}))
        return 0
    print(f"{ok} of {a.seeds} seeds succeeded; skating ratio (contact pairs, median slide m/s) by time into the step")
    for group, rows in table.items():
        print(group)
        for w, f in rows:
            ratio = f["skating_ratio"]
            print(f"  {w:>14s}  {'-' if ratio is None else f'{ratio:.3f}':>6s}  ({f['contact_pairs']} pairs, "
                  f"{f['slide_median_mps']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
