"""How different are the clips of a batch of seeds? (issue 23)

    python -m training.variety SCENE INSTRUCTION [--seeds 16] [--first-seed 0] [--style S] [--speed V]
                               [--no-variety] [--no-reference] [--models DIR] [--json]

Runs the job once per seed through worker.pipeline (embedded, as `interscene
synthesize` does), each seed with its own `worker.scheduler.JobVariety`
(`--no-variety`: every seed with the reference character's choices, so only the
initial joint noise differs: the service before issue 23), and measures the
successful clips against each other:

- body distance (m), the variety figure: two clips are aligned in time by dynamic
  time warping over their frames at DTW_HZ; the cost of a pair of frames is the
  mean over the 15 bodies of the distance between the same body's world positions;
  the figure is the mean cost along the warping path. `mean` is over all pairs of
  seeds, `min` the closest pair (the issue's bar: no two seeds within 5 cm).
  Overall (every frame) and per user action (the frames whose action index is it).
- pose distance (m): the same in each frame's heading frame (root xy at the
  origin, facing +x): the body without its path. Per action, over the frames of
  its walks; compared with the reference walks.
- sit-down distance (m): the body distance over the frames of each sit step (the
  sit policy's own part), and the seated-pose spread: the body distance between
  the last frames of that step (seated), over pairs of seeds.
- walk speed (m/s): per clip, the mean root speed over its walk and follow steps'
  frames faster than 0.3 m/s (simulation.motion_quality's walk_speed_mps); min,
  max, std and span over the seeds. Durations: per action and overall.
- motion quality (simulation.motion_quality, the figures of every job's metrics):
  pooled over the successful clips, all frames and per kind of step (walk and
  follow, sit, get-up, pauses on a seat, standing pauses), so the skating ratio of
  the varied motions is measured with the same definition as the evals'.

Reference (unless `--no-reference`): the same figures over the reference library
(training/motions/clips): the walking clips (names walk*: pose distance and walk
speed) and, per seat height, the sit-down clips made for it (the same seat
approached from different sides: sit-down distance over the last SIT_REF_BEFORE_S
before the clip is seated and SIT_REF_AFTER_S after, and the seated-pose spread of
their last frames), each in its seat's frame.

Bars (the issue's): at least 15 of 16 succeed; the walk speeds span 0.3 m/s; no two
seeds within 5 cm; the sit-down and walk pose variety at least half the reference's;
the skating ratio over all frames at most 0.05 (issue 21's bar).
"""
from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from pathlib import Path
from typing import Sequence

import numpy as np

from simulation import humanoid as H
from simulation import observations as O

DTW_HZ = 10.0  # frames per second the sequences are compared at
SIT_REF_BEFORE_S = 2.0
SIT_REF_AFTER_S = 1.0
MIN_SEPARATION_M = 0.05  # the issue's bar for the closest pair of seeds
MIN_SUCCESS_SHARE = 15 / 16
MIN_SPEED_SPAN = 0.3  # m/s
MIN_REFERENCE_SHARE = 0.5
MAX_SKATING_RATIO = 0.05  # issue 21's bar, held for the varied motions too
# Steps pooled together in the motion-quality figures, by (kind, policy): a pause
# on a seat is the sit policy's, a standing one the follow policy's, and they skate
# for different reasons.
STEP_GROUPS = {"walk": (("walk", "follow"), ("follow", "follow")), "sit": (("sit", "sit"),),
               "getup": (("getup", "getup"),), "seated_idle": (("idle", "sit"),),
               "standing_idle": (("idle", "follow"),)}


# ---------------------------------------------------------------------------
# Distances
# ---------------------------------------------------------------------------


def dtw_mean_cost(cost: np.ndarray) -> float:
    """The mean cost along the dynamic-time-warping path through `cost` (n, m):
    the path from (0, 0) to (n-1, m-1) in steps of (1, 0), (0, 1) or (1, 1) whose
    summed cost is least, that sum over its length. Computed one anti-diagonal at a
    time (each depends only on the two before it)."""
    n, m = cost.shape
    total = np.full((n + 1, m + 1), np.inf)
    length = np.zeros((n + 1, m + 1))
    total[0, 0] = 0.0
    for d in range(2, n + m + 1):
        i = np.arange(max(1, d - m), min(n, d - 1) + 1)
        j = d - i
        cands = np.stack([total[i - 1, j - 1], total[i - 1, j], total[i, j - 1]])
        lens = np.stack([length[i - 1, j - 1], length[i - 1, j], length[i, j - 1]])
        k = np.argmin(cands, axis=0)
        cols = np.arange(len(i))
        total[i, j] = cost[i - 1, j - 1] + cands[k, cols]
        length[i, j] = lens[k, cols] + 1
    return float(total[n, m] / length[n, m])


def body_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Mean per-body distance (m) of two body-position sequences (T, 15, 3) after
    dynamic time warping (see the module docstring)."""
    cost = np.linalg.norm(a[:, None] - b[None], axis=-1).mean(axis=-1)
    return dtw_mean_cost(cost)


def subsample(pos: np.ndarray, fps: float) -> np.ndarray:
    step = max(1, int(round(fps / DTW_HZ)))
    return pos[::step] if len(pos) > step else pos


def heading_frame(body_pos: np.ndarray, root_quat: np.ndarray) -> np.ndarray:
    """Body positions (T, 15, 3) with each frame's root at the origin of the floor
    and its heading along +x."""
    yaw = O.heading_yaw(O.quat_to_mat(root_quat))
    c, s = np.cos(-yaw)[:, None], np.sin(-yaw)[:, None]
    rel = body_pos - np.concatenate([body_pos[:, :1, :2], np.zeros_like(body_pos[:, :1, :1])], axis=-1)
    out = rel.copy()
    out[..., 0] = c * rel[..., 0] - s * rel[..., 1]
    out[..., 1] = s * rel[..., 0] + c * rel[..., 1]
    return out


def object_frame(body_pos: np.ndarray, position: Sequence[float], yaw_deg: float) -> np.ndarray:
    """Body positions (T, 15, 3) in the frame of an object at `position`, `yaw_deg`."""
    a = -np.radians(yaw_deg)
    rel = body_pos - np.asarray([position[0], position[1], 0.0])
    out = rel.copy()
    out[..., 0] = np.cos(a) * rel[..., 0] - np.sin(a) * rel[..., 1]
    out[..., 1] = np.sin(a) * rel[..., 0] + np.cos(a) * rel[..., 1]
    return out


def pairwise(sequences: dict, fps: float = 1.0 / H.CONTROL_DT, *, frames: bool = True) -> dict | None:
    """{mean, min, closest: [key, key], pairs} of `body_distance` over all pairs of
    `sequences` (key -> (T, 15, 3)); `frames` False: single poses (15, 3) compared
    directly. None with fewer than two."""
    keys = [k for k, v in sequences.items() if v is not None and len(v)]
    if len(keys) < 2:
        return None
    seqs = {k: subsample(np.asarray(sequences[k], float), fps) if frames else np.asarray(sequences[k], float)
            for k in keys}
    dist = {}
    for a, b in itertools.combinations(keys, 2):
        if frames:
            dist[(a, b)] = body_distance(seqs[a], seqs[b])
        else:
            dist[(a, b)] = float(np.linalg.norm(seqs[a] - seqs[b], axis=-1).mean())
    closest = min(dist, key=dist.get)
    return {"mean": round(float(np.mean(list(dist.values()))), 4), "min": round(dist[closest], 4),
            "closest": list(closest), "pairs": len(dist)}


def spread(values: Sequence[float]) -> dict | None:
    v = np.asarray([x for x in values if x is not None], float)
    if not v.size:
        return None
    return {"min": round(float(v.min()), 4), "max": round(float(v.max()), 4), "std": round(float(v.std()), 4),
            "span": round(float(v.max() - v.min()), 4), "n": int(v.size)}


# ---------------------------------------------------------------------------
# The service's clips
# ---------------------------------------------------------------------------


def run_seeds(scene, instruction, seeds: Sequence[int], *, style: str = "default", speed: float | None = None,
              varied: bool = True, models_dir: str = "models", progress=None) -> dict:
    """seed -> (clip, metrics, JobVariety) of one job per seed through worker.pipeline."""
    from services.schemas import JobOptions
    from simulation.clip import Clip
    from simulation.scene_model import build_scene_model
    from worker import pipeline as PL
    from worker.policy import PolicySet
    from worker.scheduler import JobVariety

    policies = PolicySet.load(models_dir)
    shared = PL.scene_planner(scene, build_scene_model(scene))
    out = {}
    for seed in seeds:
        options = JobOptions(seed=seed, style=style, speed=speed, formats=["npz"])
        variety = JobVariety.from_options(options) if varied else JobVariety(seed, style, speed, drawn=False)
        result = PL.run_job(scene, instruction, options, policies=policies, planner=shared.for_job(variety))
        out[seed] = (Clip.from_npz_bytes(result.files["npz"]), result.metrics, variety)
        if progress is not None:
            progress(seed, result.metrics)
    return out


def walk_speed(clip) -> float | None:
    """Mean root speed of a clip's walking (simulation.motion_quality) over its walk and follow steps."""
    from simulation.motion_quality import motion_quality

    walks = [s["index"] for s in clip.steps if s["kind"] in ("walk", "follow")]
    segments = [clip.qpos[clip.step_index == i] for i in walks]
    return motion_quality(segments, 1.0 / clip.fps, walking=True).get("walk_speed_mps")


def motion_figures(clips: Sequence) -> dict:
    """Motion quality pooled over the clips: all frames, and each STEP_GROUPS kind's."""
    from simulation.motion_quality import motion_quality

    dt = 1.0 / clips[0].fps if clips else H.CONTROL_DT
    out = {"all": motion_quality([c.qpos for c in clips], dt, walking=True) if clips else None}
    for group, members in STEP_GROUPS.items():
        # one sequence per step: frames of two steps are not a contact pair
        segments = [c.qpos[c.step_index == s["index"]] for c in clips for s in c.steps
                    if (s["kind"], s["policy"]) in members]
        segments = [q for q in segments if len(q) > 1]
        out[group] = motion_quality(segments, dt, walking=group == "walk") if segments else None
    return out


def clip_figures(runs: dict, instruction) -> dict:
    """The figures of the module docstring over the successful clips of `runs`."""
    from worker.scheduler import describe_action

    ok = {s: r for s, r in runs.items() if r[1].get("success")}
    fps = next(iter(runs.values()))[0].fps if runs else 30.0
    overall = {
        "body_distance_m": pairwise({s: c.body_pos for s, (c, _, _) in ok.items()}, fps),
        "duration_s": spread([m["duration_s"] for _, m, _ in ok.values()]),
        "walk_speed_mps": spread([walk_speed(c) for c, _, _ in ok.values()]),
    }
    motion = motion_figures([c for c, _, _ in ok.values()])
    actions = []
    for j, act in enumerate(instruction.actions):
        fig = {"index": j, "label": describe_action(act)}
        fig["body_distance_m"] = pairwise({s: c.body_pos[c.action_index == j] for s, (c, _, _) in ok.items()}, fps)
        fig["duration_s"] = spread([float((c.action_index == j).sum()) / c.fps for c, _, _ in ok.values()])
        walks = {}
        sit_downs, seated = {}, {}
        for s, (c, _, _) in ok.items():
            mine = [st for st in c.steps if st["action_index"] == j]
            w = np.isin(c.step_index, [st["index"] for st in mine if st["kind"] in ("walk", "follow")])
            if w.any():
                walks[s] = heading_frame(c.body_pos[w], c.root_quat[w])
            for st in mine:
                if st["kind"] == "sit":
                    f = c.step_index == st["index"]
                    sit_downs[s], seated[s] = c.body_pos[f], c.body_pos[f][-1]
        if walks:
            fig["walk_pose_distance_m"] = pairwise(walks, fps)
        if sit_downs:
            fig["sit_down_distance_m"] = pairwise(sit_downs, fps)
            fig["seated_pose_spread_m"] = pairwise(seated, frames=False)
        actions.append(fig)
    return {"overall": overall, "actions": actions, "motion": motion}


# ---------------------------------------------------------------------------
# The reference library
# ---------------------------------------------------------------------------


def reference_figures() -> dict:
    """The same figures over the reference clips (see the module docstring)."""
    from simulation.motion import Motion
    from simulation.motion_quality import motion_quality
    from training.motion_lib import CLIP_DIR

    clips = [Motion.load(p) for p in sorted(CLIP_DIR.glob("*.npz"))]
    walks = [m for m in clips if m.name.startswith("walk") and "locomotion" in m.tags]
    poses = {}
    for m in walks:
        bs = O.body_states(m.qpos, np.zeros((m.num_frames, H.QVEL_SIZE)))
        poses[m.name] = heading_frame(bs.pos, m.qpos[:, 3:7])
    fps = walks[0].fps if walks else 30.0
    walk = {"clips": [m.name for m in walks], "pose_distance_m": pairwise(poses, fps),
            "walk_speed_mps": spread([motion_quality([m.qpos], 1.0 / m.fps, walking=True)["walk_speed_mps"]
                                      for m in walks])}
    groups: dict[str, dict] = {}
    for m in clips:
        meta = m.meta or {}
        if not m.name.startswith("sit_down_") or not meta.get("object") or "seated_from" not in meta.get("phases", {}):
            continue
        height = m.name.split("_")[2]  # sit_down_h042_...: one seat height, one chair
        obj = meta["object"]
        bs = O.body_states(m.qpos, np.zeros((m.num_frames, H.QVEL_SIZE)))
        local = object_frame(bs.pos, obj["position"], float(obj["yaw_deg"]))
        f0 = meta["phases"]["seated_from"]
        a, b = max(0, f0 - int(SIT_REF_BEFORE_S * m.fps)), min(m.num_frames, f0 + int(SIT_REF_AFTER_S * m.fps))
        g = groups.setdefault(height, {"sit_down": {}, "seated": {}})
        g["sit_down"][m.name] = local[a:b]
        g["seated"][m.name] = local[-1]
    per_height = {h: {"clips": len(g["sit_down"]), "sit_down_distance_m": pairwise(g["sit_down"], fps),
                      "seated_pose_spread_m": pairwise(g["seated"], frames=False)} for h, g in sorted(groups.items())}

    def mean_of(key: str) -> dict | None:
        figs = [v[key] for v in per_height.values() if v[key] is not None]
        if not figs:
            return None
        return {"mean": round(float(np.mean([f["mean"] for f in figs])), 4),
                "min": round(float(min(f["min"] for f in figs)), 4)}

    return {"walk": walk, "sit": {"sit_down_distance_m": mean_of("sit_down_distance_m"),
                                  "seated_pose_spread_m": mean_of("seated_pose_spread_m"),
                                  "per_seat_height": per_height}}


# ---------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------


def _mean_over_actions(actions: list[dict], key: str) -> float | None:
    vals = [a[key]["mean"] for a in actions if a.get(key)]
    return round(float(np.mean(vals)), 4) if vals else None


def bars(report: dict) -> dict:
    """The issue's bars against the figures (None where a figure is missing)."""
    n = len(report["seeds"])
    ok = report["success"]["count"]
    overall = report["overall"]
    out = {"success": ok >= MIN_SUCCESS_SHARE * n,
           "walk_speed_span": None if not overall["walk_speed_mps"] else
           overall["walk_speed_mps"]["span"] >= MIN_SPEED_SPAN,
           "min_pairwise_distance": None if not overall["body_distance_m"] else
           overall["body_distance_m"]["min"] >= MIN_SEPARATION_M}
    skating = (report.get("motion") or {}).get("all") or {}
    out["skating_ratio"] = (None if skating.get("skating_ratio") is None else
                            skating["skating_ratio"] <= MAX_SKATING_RATIO)
    ref = report.get("reference")
    if ref:
        for key, ref_fig in (("sit_down_distance_m", ref["sit"]["sit_down_distance_m"]),
                             ("walk_pose_distance_m", ref["walk"]["pose_distance_m"])):
            mine = _mean_over_actions(report["actions"], key)
            out[f"{key}_vs_reference"] = (None if mine is None or not ref_fig else
                                          mine >= MIN_REFERENCE_SHARE * ref_fig["mean"])
    return out


def variety_report(scene, instruction, seeds: Sequence[int], *, style: str = "default", speed: float | None = None,
                   varied: bool = True, reference: bool = True, models_dir: str = "models", progress=None) -> dict:
    t0 = time.perf_counter()
    runs = run_seeds(scene, instruction, seeds, style=style, speed=speed, varied=varied, models_dir=models_dir,
                     progress=progress)
    t1 = time.perf_counter()
    figs = clip_figures(runs, instruction)
    report = {
        "seeds": list(seeds), "style": style, "speed": speed, "variety": varied,
        "success": {"count": sum(bool(m.get("success")) for _, m, _ in runs.values()), "of": len(runs),
                    "failures": {str(s): m.get("failure") for s, (_, m, _) in runs.items() if not m.get("success")}},
        **figs,
        "per_seed": [{"seed": s, "success": bool(m.get("success")), "duration_s": m.get("duration_s"),
                      "walk_speed_mps": walk_speed(c), **{k: v for k, v in var.describe().items() if k != "seed"}}
                     for s, (c, m, var) in runs.items()],
    }
    if reference:
        report["reference"] = reference_figures()
    report["bars"] = bars(report)
    report["wall_s"] = {"jobs": round(t1 - t0, 1), "figures": round(time.perf_counter() - t1, 1)}
    return report


def _fmt(fig: dict | None, key: str = "mean") -> str:
    return "-" if not fig else f"{fig[key]:.3f}"


def summary(r: dict) -> str:
    o = r["overall"]
    lines = [f"seeds {r['seeds'][0]}..{r['seeds'][-1]} ({len(r['seeds'])}), style {r['style']}, "
             f"variety {'on' if r['variety'] else 'off'}: {r['success']['count']}/{r['success']['of']} succeeded",
             f"overall: body distance mean {_fmt(o['body_distance_m'])} m, min {_fmt(o['body_distance_m'], 'min')} m; "
             f"duration {_fmt(o['duration_s'], 'min')}-{_fmt(o['duration_s'], 'max')} s; "
             f"walk speed {_fmt(o['walk_speed_mps'], 'min')}-{_fmt(o['walk_speed_mps'], 'max')} m/s "
             f"(span {_fmt(o['walk_speed_mps'], 'span')})"]
    for a in r["actions"]:
        extra = ""
        if a.get("walk_pose_distance_m"):
            extra += f", walk pose {_fmt(a['walk_pose_distance_m'])}"
        if a.get("sit_down_distance_m"):
            extra += (f", sit-down {_fmt(a['sit_down_distance_m'])}, seated spread "
                      f"{_fmt(a['seated_pose_spread_m'])}")
        lines.append(f"  action {a['index']} ({a['label']}): body {_fmt(a['body_distance_m'])} m "
                     f"(min {_fmt(a['body_distance_m'], 'min')}), duration {_fmt(a['duration_s'], 'min')}-"
                     f"{_fmt(a['duration_s'], 'max')} s{extra}")
    for group, q in (r.get("motion") or {}).items():
        if q:
            lines.append(f"motion ({group}): skating {q['skating_ratio']}, median slide {q['slide_median_mps']} m/s "
                         f"over {q['contact_pairs']} contact pairs")
    ref = r.get("reference")
    if ref:
        lines.append(f"reference: walks pose {_fmt(ref['walk']['pose_distance_m'])} m, speed "
                     f"{_fmt(ref['walk']['walk_speed_mps'], 'min')}-{_fmt(ref['walk']['walk_speed_mps'], 'max')} m/s; "
                     f"sit-downs {_fmt(ref['sit']['sit_down_distance_m'])} m, seated spread "
                     f"{_fmt(ref['sit']['seated_pose_spread_m'])} m")
    lines.append("bars: " + ", ".join(f"{k} {'ok' if v else ('-' if v is None else 'MISSED')}"
                                      for k, v in r["bars"].items()))
    for s, why in r["success"]["failures"].items():
        lines.append(f"  seed {s} failed: {why}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    from services.schemas import Instruction, Scene

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene", help="scene JSON")
    p.add_argument("instruction", help="instruction JSON")
    p.add_argument("--seeds", type=int, default=16, help="how many seeds (default 16)")
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--style", default="default", help="options.style of every job")
    p.add_argument("--speed", type=float, default=None, help="options.speed of every job (m/s)")
    p.add_argument("--no-variety", action="store_true",
                   help="every seed takes the reference character's choices (the service before issue 23)")
    p.add_argument("--no-reference", action="store_true", help="skip the reference library's figures")
    p.add_argument("--models", default="models")
    p.add_argument("--json", action="store_true", help="print the report as one JSON document")
    a = p.parse_args(argv)
    scene = Scene.model_validate_json(Path(a.scene).read_text())
    instruction = Instruction.model_validate_json(Path(a.instruction).read_text())
    seeds = list(range(a.first_seed, a.first_seed + a.seeds))

    def progress(seed, m):
        print(f"seed {seed}: {m.get('status')} {m.get('duration_s')} s", file=sys.stderr, flush=True)

    r = variety_report(scene, instruction, seeds, style=a.style, speed=a.speed, varied=not a.no_variety,
                       reference=not a.no_reference, models_dir=a.models, progress=progress)
    print(json.dumps(r, indent=2) if a.json else summary(r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
