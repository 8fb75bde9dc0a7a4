"""The motion-quality figures of each reference clip on its own.

`interscene eval` puts the pooled figures of a task's reference clips beside the
policy's; pooled, the long procedural clips hide what the short mocap cycles do.
This lists them clip by clip, with each clip's share of the discriminator's demo
transitions (every consecutive frame pair of every clip counts once).

    python -m training.analysis.reference_quality [--tags locomotion] [--json]
"""
from __future__ import annotations

import argparse
import json

from simulation.motion_quality import motion_quality
from training.motion_lib import MotionLibrary


def clip_figures(tags: tuple[str, ...]) -> list[dict]:
    lib = MotionLibrary.from_dir(tags=tags)
    pairs = sum(m.num_frames - 1 for m in lib.motions)
    rows = []
    for m in lib.motions:
        q = motion_quality([m.qpos], 1.0 / m.fps, walking=True)
        rows.append({"clip": m.name, "source": m.meta.get("source", "generated"), "frames": m.num_frames,
                     "demo_share": round((m.num_frames - 1) / pairs, 4), **q})
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tags", nargs="+", default=["locomotion"])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rows = clip_figures(tuple(args.tags))
    if args.json:
        print(json.dumps(rows))
        return 0
    print(f"{'clip':24s} {'source':10s} {'frames':>6s} {'demo':>6s} {'skating':>8s} {'slide':>7s} {'speed':>6s}")
    for r in rows:
        speed = "" if r["walk_speed_mps"] is None else f"{r['walk_speed_mps']:.2f}"
        print(f"{r['clip']:24s} {r['source']:10s} {r['frames']:6d} {r['demo_share']:6.3f} "
              f"{r['skating_ratio']:8.3f} {r['slide_median_mps']:7.3f} {speed:>6s}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
