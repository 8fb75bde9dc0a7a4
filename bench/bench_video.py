"""MP4 export benchmark: a 30 s clip at 640x360, 30 fps, on one core, the previous
settings against the fast path, in the same run.

The clip is synthesized first (examples/living_room by default: its three sits,
then an idle that pads it to --seconds; not timed), or read with --clip. Then
services.exports.video.clip_to_mp4 runs, pinned to one CPU (--cpu; ffmpeg inherits
the affinity), with

- baseline: quality="full", the settings of the exports before the fast path
  (shadows, 4x multisampling, the model's tessellation and its infinite grid floor,
  x264 veryfast on 2 threads),
- fast: quality="fast", the default (no shadows or multisampling, a coarse floor,
  bilinear textures, x264 superfast with a 10-frame lookahead on 1 thread),

each end to end (scene model, renderer setup, rendering, ffmpeg, reading the file
back), after one warm-up export of a second of the clip. Every MP4 is checked for
its frame count and size. Reported per variant (median of the runs): wall seconds
and frames per wall second; CPU seconds (this process and ffmpeg) and frames per
CPU second, which is the one-core figure when other jobs share the core (on an idle
core the two agree). Target: >= 60 frames/s, a 30 s clip in <= 15 s.

    .venv/bin/python bench/bench_video.py [--example living_room] [--seconds 30] [--repeat 3]
        [--baseline-repeat 1] [--no-baseline] [--clip CLIP.npz --scene SCENE.json] [--cpu 0]
        [--resolution 640x360] [--fps 30] [--cli] [--keep DIR] [--check]

--cli also times `interscene export CLIP --format mp4` once as a subprocess (Python
start-up and imports included). --keep DIR writes the MP4s there. A summary goes to
stderr, one JSON line to stdout; --check exits 1 when the fast path misses a target.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

TARGET_FPS = 60.0
TARGET_S_PER_30S = 15.0


def mp4_frames(data: bytes) -> tuple[int, int, int]:
    """(samples, width, height) of the first video track, from the MP4 boxes."""
    def boxes(s, e):
        off = s
        while off + 8 <= e:
            size, kind = struct.unpack_from(">I4s", data, off)
            head = 8
            if size == 1:
                size, head = struct.unpack_from(">Q", data, off + 8)[0], 16
            elif size == 0:
                size = e - off
            yield kind, off + head, off + size
            off += size

    def find(kind, s, e):
        for k, a, b in boxes(s, e):
            if k == kind:
                return a, b
        raise ValueError(f"no {kind!r} box")

    stbl = find(b"stbl", *find(b"minf", *find(b"mdia", *find(b"trak", *find(b"moov", 0, len(data))))))
    a, _ = find(b"stsd", *stbl)
    w, h = struct.unpack_from(">HH", data, a + 8 + 8 + 24)
    a, _ = find(b"stsz", *stbl)
    return struct.unpack_from(">I", data, a + 8)[0], w, h


def synthesize(example: str, seconds: float):
    from services.exports.common import load_clip
    from services.schemas import Instruction, JobOptions, Scene
    from worker.pipeline import run_job

    d = REPO / "examples" / example
    scene = Scene.model_validate_json((d / "scene.json").read_text())
    raw = json.loads((d / "instruction.json").read_text())
    raw["actions"].append({"do": "idle", "seconds": min(60.0, seconds)})  # pad; max_seconds cuts the clip
    res = run_job(scene, Instruction.model_validate(raw), JobOptions(seed=0, max_seconds=seconds, formats=["npz"]))
    return load_clip(res.files["npz"]), json.loads((d / "scene.json").read_text()), res.metrics


def children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def export_once(clip, scene, resolution, fps, quality) -> dict:
    from services.exports.video import clip_to_mp4

    c0, k0, t0 = time.process_time(), children_cpu(), time.perf_counter()
    data = clip_to_mp4(clip, scene, resolution, fps, quality=quality)
    wall = time.perf_counter() - t0
    cpu_self, cpu_ffmpeg = time.process_time() - c0, children_cpu() - k0
    return {"wall_s": wall, "cpu_s": cpu_self + cpu_ffmpeg, "cpu_render_s": cpu_self, "cpu_ffmpeg_s": cpu_ffmpeg,
            "bytes": len(data), "data": data}


def summary(runs: list[dict], frames: int) -> dict:
    wall = statistics.median(r["wall_s"] for r in runs)
    cpu = statistics.median(r["cpu_s"] for r in runs)
    return {"fps": round(frames / wall, 1), "seconds": round(wall, 2), "fps_cpu": round(frames / cpu, 1),
            "cpu_seconds": round(cpu, 2),
            "cpu_render_s": round(statistics.median(r["cpu_render_s"] for r in runs), 2),
            "cpu_ffmpeg_s": round(statistics.median(r["cpu_ffmpeg_s"] for r in runs), 2),
            "mb": round(runs[0]["bytes"] / 1e6, 2), "runs": len(runs),
            "wall_runs_s": [round(r["wall_s"], 2) for r in runs], "cpu_runs_s": [round(r["cpu_s"], 2) for r in runs]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--example", default="living_room")
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--clip", default=None, help="a clip (npz/json) instead of synthesizing one")
    ap.add_argument("--scene", default=None, help="the scene JSON of --clip")
    ap.add_argument("--repeat", type=int, default=3, help="fast-path runs (median)")
    ap.add_argument("--baseline-repeat", type=int, default=1, help="baseline runs (median)")
    ap.add_argument("--no-baseline", action="store_true")
    ap.add_argument("--cpu", type=int, default=0, help="the one CPU to run on (-1: no pinning)")
    ap.add_argument("--resolution", default="640x360")
    ap.add_argument("--fps", type=float, default=30.0)
    ap.add_argument("--cli", action="store_true", help="also time `interscene export` end to end once")
    ap.add_argument("--keep", default=None, help="write the MP4s into this folder")
    ap.add_argument("--check", action="store_true", help="exit 1 when the fast path misses a target")
    args = ap.parse_args(argv)

    if args.cpu >= 0:
        os.sched_setaffinity(0, {args.cpu})  # before any thread or ffmpeg starts: all inherit it
    import services  # noqa: F401  (picks MUJOCO_GL before mujoco is imported)
    from services.exports.common import frame_times, load_clip
    from services.exports.video import output_times, parse_resolution

    err = sys.stderr
    if args.clip:
        clip = load_clip(args.clip)
        scene = json.loads(Path(args.scene).read_text()) if args.scene else None
        source = args.clip
    else:
        t0 = time.perf_counter()
        clip, scene, metrics = synthesize(args.example, args.seconds)
        status = "cut at the limit" if "time limit" in str(metrics.get("failure")) else metrics["status"]
        source = f"examples/{args.example} + idle pad, seed 0 ({status})"
        print(f"synthesized {source}: {float(frame_times(clip)[-1]):.2f} s in {time.perf_counter() - t0:.1f} s",
              file=err)
    w, h = parse_resolution(args.resolution)
    frames = len(output_times(clip, args.fps))
    clip_s = float(frame_times(clip)[-1])
    # Warm-up (untimed): imports, the scene model cache, the GL driver, on a second of the clip.
    from services.exports.common import clip_from_qpos

    export_once(clip_from_qpos(clip.qpos[: int(clip.fps) + 1], fps=clip.fps), scene, (w, h), args.fps, "fast")
    keep = Path(args.keep) if args.keep else None
    if keep:
        keep.mkdir(parents=True, exist_ok=True)
    runs: dict[str, list[dict]] = {"full": [], "fast": []}
    n_base = 0 if args.no_baseline else max(1, args.baseline_repeat)
    for i in range(max(n_base, args.repeat)):
        for quality, n in (("full", n_base), ("fast", args.repeat)):
            if i >= n:
                continue
            r = export_once(clip, scene, (w, h), args.fps, quality)
            got = mp4_frames(r["data"])
            if got != (frames, w, h):
                raise SystemExit(f"{quality}: the MP4 has {got[0]} frames of {got[1]}x{got[2]}, "
                                 f"expected {frames} of {w}x{h}")
            if keep:
                (keep / f"{quality}.mp4").write_bytes(r["data"])
            del r["data"]
            runs[quality].append(r)
            print(f"  {quality:4s} run {len(runs[quality])}: {r['wall_s']:6.2f} s wall "
                  f"({frames / r['wall_s']:5.1f} fps), {r['cpu_s']:6.2f} CPU-s ({frames / r['cpu_s']:5.1f} fps "
                  f"per core; ffmpeg {r['cpu_ffmpeg_s']:.2f})", file=err)
    out = {"bench": "video", "source": source, "clip_s": round(clip_s, 2), "frames": frames,
           "resolution": f"{w}x{h}", "fps_out": args.fps, "cpu": args.cpu if args.cpu >= 0 else None,
           "lp_num_threads": os.environ.get("LP_NUM_THREADS"), "mujoco_gl": os.environ.get("MUJOCO_GL"),
           "fast": summary(runs["fast"], frames)}
    if runs["full"]:
        out["baseline"] = summary(runs["full"], frames)
        out["speedup"] = round(out["baseline"]["seconds"] / out["fast"]["seconds"], 2)
        out["speedup_cpu"] = round(out["baseline"]["cpu_seconds"] / out["fast"]["cpu_seconds"], 2)
    if args.cli:
        with tempfile.TemporaryDirectory() as d:
            cp, sp = Path(d) / "clip.npz", Path(d) / "scene.json"
            cp.write_bytes(clip.to_npz_bytes())
            sp.write_text(json.dumps(scene) if scene is not None else "null")
            cmd = [str(REPO / ".venv" / "bin" / "interscene"), "export", str(cp), "--format", "mp4", "-q",
                   "--resolution", f"{w}x{h}", "--fps", f"{args.fps:g}"] + (["--scene", str(sp)] if scene else [])
            k0, t0 = children_cpu(), time.perf_counter()
            subprocess.run(cmd, check=True, cwd=REPO)
            out["cli"] = {"seconds": round(time.perf_counter() - t0, 2), "cpu_seconds": round(children_cpu() - k0, 2)}
            out["cli"]["fps"] = round(frames / out["cli"]["seconds"], 1)
            got = mp4_frames(cp.with_suffix(".mp4").read_bytes())
            assert got == (frames, w, h), got
    f = out["fast"]
    scale = 30.0 / clip_s if clip_s > 0 else 1.0
    out["target"] = {"fps": TARGET_FPS, "seconds_per_30s_clip": TARGET_S_PER_30S,
                     "fast_seconds_per_30s_clip": round(f["seconds"] * scale, 2),
                     "met_wall": f["fps"] >= TARGET_FPS, "met_cpu": f["fps_cpu"] >= TARGET_FPS}
    print(f"{clip_s:.1f} s clip, {frames} frames at {w}x{h}, {args.fps:g} fps, one core:", file=err)
    if "baseline" in out:
        b = out["baseline"]
        print(f"  baseline (full): {b['seconds']:7.2f} s  {b['fps']:6.1f} fps wall, {b['fps_cpu']:6.1f} fps per CPU-s",
              file=err)
    print(f"  fast           : {f['seconds']:7.2f} s  {f['fps']:6.1f} fps wall, {f['fps_cpu']:6.1f} fps per CPU-s "
          f"(target >= {TARGET_FPS:g})", file=err)
    if "cli" in out:
        print(f"  CLI end to end : {out['cli']['seconds']:7.2f} s (fast)", file=err)
    print(json.dumps(out))
    if args.check and not (out["target"]["met_wall"] or out["target"]["met_cpu"]):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
