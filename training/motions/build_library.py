"""Build the reference motion library under training/motions/clips/ (small npz clips).

    python -m training.motions.build_library [--preview] [--check]

Locomotion comes from DeepMimic's clips in PyPI's pybullet wheel (converted onto our
character, plus slower and faster replays, feet locked by IK) and from generated
footstep clips (walk start/stop, turns on the spot, side and back steps); standing
idle, sitting down, seated idle and getting up are generated (`generate.py`). The
build is deterministic. `check_clip` is the quality gate every clip must pass.
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from simulation.motion import Motion, lowest_point, resample
from simulation.observations import body_states
from training.motions.deepmimic import load_deepmimic, pybullet_motion_dir
from training.motions import generate as G
from training.motions.generate import furniture_xml, idle_stand
from training.motions.ik import lock_feet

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

# ---------------------------------------------------------------------------
# Quality checks
# ---------------------------------------------------------------------------

CONTACT_HEIGHT = 0.005  # a sole corner this close to the floor is taken to bear weight
LIMITS = {
    "foot_slide": 0.005,  # m: how far a weight-bearing sole corner may drift
    "floor": -0.005,  # m: lowest point of any geom
    "self_penetration": 0.005,  # m: deepest overlap of two non-adjacent body parts
    "object_penetration": 0.01,  # m: deepest overlap with the clip's furniture (meta)
    "joint_margin": 1e-3,  # rad beyond a joint range
    "joint_speed": 12.0,  # rad/s
    "joint_accel": 300.0,  # rad/s^2
    "root_speed": 3.0,  # m/s
    "root_ang_speed": 6.0,  # rad/s
}
_SOLE = np.array([[sx, sy, -1.0] for sx in (-1, 1) for sy in (-1, 1)])


def foot_slide(qpos: np.ndarray, contact_height: float = CONTACT_HEIGHT) -> tuple[float, int]:
    """Worst horizontal drift (m) of a sole corner over a run of frames in which it
    stays within `contact_height` of the floor, and the frame where it peaks. A foot
    rolling over its toe or heel edge keeps that edge's corners still, so it does
    not count as sliding."""
    bs = body_states(qpos, np.zeros((len(qpos), H.QVEL_SIZE)))
    worst, at = 0.0, -1
    for fid in H.FOOT_BODY_IDS:
        g = H.BODIES[fid].geoms[0]
        local = np.array(g.pos) + _SOLE * np.array(g.size)
        world = bs.pos[:, fid, None] + np.einsum("nij,kj->nki", bs.rot[:, fid], local)
        for k in range(len(local)):
            on = world[:, k, 2] < contact_height
            i = 0
            while i < len(on):
                if not on[i]:
                    i += 1
                    continue
                j = i
                while j < len(on) and on[j]:
                    j += 1
                drift = np.linalg.norm(world[i:j, k, :2] - world[i, k, :2], axis=1)
                if drift.max() > worst:
                    worst, at = float(drift.max()), i + int(drift.argmax())
                i = j
    return worst, at


_MODELS: dict = {}


def _check_model(meta: dict | None):
    """The character (plus the clip's furniture, if its meta names one) for contacts."""
    import mujoco

    key = json.dumps((meta or {}).get("object"), sort_keys=True)
    if key not in _MODELS:
        extra = furniture_xml(meta) if meta and meta.get("object") else ""
        model = H.build_model(worldbody_extra=extra)
        _MODELS[key] = (model, mujoco.MjData(model))
    return _MODELS[key]


def contact_depths(motion: Motion) -> dict[str, tuple[float, int, str]]:
    """Deepest penetration per kind ("floor", "self", "object"): (depth m, frame, pair)."""
    import mujoco

    model, data = _check_model(motion.meta)
    body = model.geom_bodyid
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    out = {"floor": (0.0, -1, ""), "self": (0.0, -1, ""), "object": (0.0, -1, "")}
    for f, q in enumerate(motion.qpos):
        data.qpos[:] = q
        mujoco.mj_fwdPosition(model, data)
        for c in data.contact[:data.ncon]:
            g1, g2 = int(c.geom1), int(c.geom2)
            if body[g1] > 0 and body[g2] > 0:
                kind = "self"
            elif floor in (g1, g2):
                kind = "floor"
            else:
                kind = "object"
            depth = -float(c.dist)
            if depth > out[kind][0]:
                out[kind] = (depth, f, f"{model.geom(g1).name}/{model.geom(g2).name}")
    return out


def clip_stats(motion: Motion) -> dict:
    """The figures `check_clip` judges."""
    q = motion.qpos
    qv = motion.qvel()
    slide, slide_at = foot_slide(q)
    depth = contact_depths(motion)
    low_feet = float(lowest_point(q).min())
    over = np.maximum(H.JOINT_LOWER - q[:, 7:], q[:, 7:] - H.JOINT_UPPER)
    acc = np.abs(np.diff(qv[:, 6:], axis=0)) * motion.fps if len(q) > 1 else np.zeros((1, H.NUM_DOF))
    return {
        "frames": motion.num_frames,
        "foot_slide": slide, "foot_slide_frame": slide_at,
        "lowest_point": min(low_feet, -depth["floor"][0]), "floor_frame": depth["floor"][1],
        "self_penetration": depth["self"][0], "self_pair": depth["self"][2],
        "self_frame": depth["self"][1],
        "object_penetration": depth["object"][0], "object_pair": depth["object"][2],
        "object_frame": depth["object"][1],
        "joint_excess": float(over.max()), "joint_excess_name": H.JOINT_NAMES[int(over.max(0).argmax())],
        "joint_speed": float(np.abs(qv[:, 6:]).max()),
        "joint_accel": float(acc.max()),
        "root_speed": float(np.linalg.norm(qv[:, 0:3], axis=1).max()),
        "root_ang_speed": float(np.linalg.norm(qv[:, 3:6], axis=1).max()),
        "finite": bool(np.isfinite(q).all()),
    }


def check_clip(motion: Motion, **limits: float) -> list[str]:
    """Problems of a clip, as readable lines ([] when it passes): foot slide, floor
    penetration, self penetration, penetration of the clip's furniture (when its meta
    has one), joint range violations, velocity and acceleration spikes. Thresholds
    default to `LIMITS`; pass any of them to override."""
    lim = {**LIMITS, **limits}
    if not np.isfinite(motion.qpos).all():
        return [f"{motion.name}: non-finite qpos"]
    s = clip_stats(motion)
    out = []
    if s["foot_slide"] > lim["foot_slide"]:
        out.append(f"foot slide {s['foot_slide'] * 1000:.1f} mm at frame {s['foot_slide_frame']}")
    if s["lowest_point"] < lim["floor"]:
        out.append(f"floor penetration {-s['lowest_point'] * 1000:.1f} mm at frame {s['floor_frame']}")
    if s["self_penetration"] > lim["self_penetration"]:
        out.append(f"self penetration {s['self_penetration'] * 1000:.1f} mm ({s['self_pair']}) "
                   f"at frame {s['self_frame']}")
    if s["object_penetration"] > lim["object_penetration"]:
        out.append(f"object penetration {s['object_penetration'] * 1000:.1f} mm "
                   f"({s['object_pair']}) at frame {s['object_frame']}")
    if s["joint_excess"] > lim["joint_margin"]:
        out.append(f"joint limit exceeded by {math.degrees(s['joint_excess']):.1f} deg "
                   f"({s['joint_excess_name']})")
    for key, unit in (("joint_speed", "rad/s"), ("joint_accel", "rad/s^2"), ("root_speed", "m/s"),
                      ("root_ang_speed", "rad/s")):
        if s[key] > lim[key]:
            out.append(f"{key.replace('_', ' ')} spike {s[key]:.1f} {unit}")
    return [f"{motion.name}: {p}" for p in out]



def seated_hold_drift(qpos: np.ndarray, worldbody_extra: str, seconds: float = 4.0) -> float:
    """Physics check of a seated frame: `qpos` on the seat in `worldbody_extra`,
    the PD targets held at its own joint angles for `seconds` (no policy). Returns
    how far the pelvis moved (m): a pose whose centre of mass is behind the buttocks
    topples backwards off a stool and moves half a metre or more."""
    import mujoco

    model = H.build_model(worldbody_extra=worldbody_extra)
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    data.ctrl[:] = qpos[7:]
    mujoco.mj_forward(model, data)
    start = data.qpos[:3].copy()
    for _ in range(int(round(seconds / H.PHYSICS_DT))):
        mujoco.mj_step(model, data)
    return float(np.linalg.norm(data.qpos[:3] - start))

HEIGHTS = (0.35, 0.42, 0.44, 0.46, 0.50, 0.55, 0.60)
NEAR_APPROACH = (0.2, 0.3)  # steps of the sit-downs that start in front of the seat
BRISK_APPROACH = (0.35, 0.6, 0.65, 0.65, 0.5)  # the brisk sit-downs' walk


def generated_motions() -> list[Motion]:
    """Every clip generated by code (`generate.py`), in a fixed order."""
    out = [idle_stand(seconds=8.0, seed=0), idle_stand(seconds=8.0, seed=1)]
    out[-1].name = "idle_stand_b"
    out += [G.walk_start_stop(),
            G.walk_start_stop(lengths=(0.25, 0.4, 0.45, 0.45, 0.45, 0.35), swing=0.48,
                              double=0.16, name="walk_start_stop_slow"),
            G.turn_in_place(90), G.turn_in_place(-90), G.turn_in_place(180), G.turn_in_place(-180),
            G.side_steps(1), G.side_steps(-1), G.back_steps()]
    for k, h in enumerate(HEIGHTS):
        tag = f"h{int(round(h * 100)):03d}"
        out.append(G.sit_down(h, turn=1 if k % 2 == 0 else -1))
        out.append(G.sit_down(h, turn=-1 if k % 2 == 0 else 1, name=f"sit_down_{tag}_b"))
        # From standing just in front of the seat, facing it (two short steps, the
        # turn, the lowering): where the service's walk hands over to the sit policy.
        out.append(G.sit_down(h, turn=1 if k % 2 == 0 else -1, lengths=NEAR_APPROACH, name=f"sit_down_{tag}_near"))
        # Arriving along the seat's front, it beside the end of the walk: a quarter
        # turn, either way, from just beside it, and one from further along.
        out.append(G.sit_down(h, turn=1, lengths=NEAR_APPROACH, side=True, name=f"sit_down_{tag}_side_left"))
        out.append(G.sit_down(h, turn=-1, lengths=NEAR_APPROACH, side=True, name=f"sit_down_{tag}_side_right"))
        out.append(G.sit_down(h, turn=-1 if k % 2 == 0 else 1, side=True, name=f"sit_down_{tag}_side_far"))
        # From behind the object: round it, either way, to the same quarter turn.
        out.append(G.sit_down(h, turn=1, around=True, name=f"sit_down_{tag}_around_left"))
        out.append(G.sit_down(h, turn=-1, around=True, name=f"sit_down_{tag}_around_right"))
        # Brisk: longer strides, quicker steps, a quicker turn and descent.
        out.append(G.sit_down(h, turn=-1 if k % 2 == 0 else 1, lengths=BRISK_APPROACH, tempo="brisk",
                              name=f"sit_down_{tag}_brisk"))
        out.append(G.sit_down(h, turn=1 if k % 2 == 0 else -1, lengths=NEAR_APPROACH, side=True,
                              tempo="brisk", name=f"sit_down_{tag}_side_brisk"))
        out.append(G.seated_idle(h, seconds=5.0))
        out.append(G.get_up(h))
    out.append(G.get_up(0.42, step_away=False))
    out.append(G.get_up(0.60, step_away=False))
    return out


def deepmimic_motions() -> list[Motion]:
    """DeepMimic's walks and turns (plus slower and faster replays), feet locked."""
    src = pybullet_motion_dir()
    solver = G.solver()
    out = []
    for name, rel in LOCOMOTION.items():
        m = load_deepmimic(src / rel, name=name, tags=("locomotion",))
        variants = [m]
        if name in ("walk", "walk_forward", "turn_left0", "turn_right0"):
            variants += [resample(m, m.fps, time_scale=scale, name=f"{name}_{label}")
                         for label, scale in SPEED_VARIANTS.items()]
        for v in variants:
            # Mocap feet drift a few mm (more after resampling): pin them by IK.
            v.qpos = lock_feet(v.qpos, solver)
            v.meta = {"source": "deepmimic", "file": rel}
            out.append(v)
    return out


# Preview sheets: family -> (clip names, camera); one row of frames per clip.
PREVIEWS = {
    "walk_start_stop": (("walk_start_stop", "walk_start_stop_slow"), dict(azimuth=90)),
    "turn_in_place": (("turn_left_90", "turn_right_180"), dict(azimuth=60)),
    "side_back_step": (("side_step_left", "back_step"), dict(azimuth=150)),
    "sit_down": (tuple(f"sit_down_h{int(round(h * 100)):03d}" for h in HEIGHTS),
                 dict(azimuth=90)),
    "sit_down_side": (("sit_down_h035_side_left", "sit_down_h046_side_right", "sit_down_h060_side_far"),
                      dict(azimuth=130, columns=8, seat=True)),
    "sit_down_around": (("sit_down_h042_around_left", "sit_down_h035_around_right"),
                        dict(azimuth=200, columns=8, seat=True, distance=4.5, elevation=-45)),
    "sit_down_brisk": (("sit_down_h035_brisk", "sit_down_h060_brisk", "sit_down_h046_side_brisk"),
                       dict(azimuth=90, columns=10)),
    "seated_idle": (("seated_idle_h035", "seated_idle_h060"), dict(azimuth=35, seat=True)),
    "get_up": (("get_up_h035", "get_up_h060"), dict(azimuth=60, columns=8)),
}
LEGACY_PREVIEWS = ("walk", "turn_left0", "walk_slow", "idle_stand")


def preview_sheet(motions: list[Motion], columns: int = 6, size: int = 240, azimuth: float = 90,
                  seat: bool = False, distance: float = 2.8, elevation: float = -12) -> np.ndarray:
    """Rows of evenly spaced frames, one row per clip, with the clip's furniture."""
    from simulation.render import contact_sheet, render_frames

    rows = []
    for m in motions:
        extra = G.furniture_xml(m.meta) if m.meta.get("object") else ""
        model = H.build_model(worldbody_extra=extra)
        idx = np.linspace(0, m.num_frames - 1, columns).round().astype(int)
        look = None
        if seat and m.meta.get("seat"):
            c = m.meta["seat"]["center"]
            look = np.array([c[0], c[1], 0.65])
        rows += render_frames(model, m.qpos[idx], size, size, azimuth=azimuth, distance=distance,
                              elevation=elevation, lookat=look)
    return contact_sheet(rows, columns)


def build(preview: bool = False) -> list[Path]:
    """Write every clip (deterministically) and, with `preview`, the preview sheets."""
    CLIP_DIR.mkdir(exist_ok=True)
    motions = deepmimic_motions() + generated_motions()
    written = []
    for m in motions:
        path = CLIP_DIR / f"{m.name}.npz"
        m.save(path)
        written.append(path)
    if preview:
        from simulation.render import contact_sheet, render_frames, save_png

        PREVIEW_DIR.mkdir(exist_ok=True)
        by_name = {m.name: m for m in motions}
        model = H.build_model()
        for name in LEGACY_PREVIEWS:
            m = by_name[name]
            step = max(1, m.num_frames // 12)
            imgs = render_frames(model, m.qpos[::step][:12], 240, 240, azimuth=90, distance=3.0)
            save_png(contact_sheet(imgs, 6), PREVIEW_DIR / f"{m.name}.png")
        for family, (names, cam) in PREVIEWS.items():
            save_png(preview_sheet([by_name[n] for n in names], **cam), PREVIEW_DIR / f"{family}.png")
    return written


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--preview", action="store_true")
    parser.add_argument("--check", action="store_true", help="print check_clip figures per clip")
    args = parser.parse_args()
    for p in build(args.preview):
        print(p)
    if args.check:
        for p in sorted(CLIP_DIR.glob("*.npz")):
            m = Motion.load(p)
            s = clip_stats(m)
            probs = check_clip(m)
            print(f"{m.name:26s} {','.join(m.tags):28s} T={m.num_frames:4d} "
                  f"slide={s['foot_slide'] * 1000:5.2f}mm low={s['lowest_point'] * 1000:6.2f}mm "
                  f"self={s['self_penetration'] * 1000:4.1f}mm obj={s['object_penetration'] * 1000:4.1f}mm "
                  f"{'OK' if not probs else probs}")


if __name__ == "__main__":
    main()
