"""Where the feet skate: the eval's contact pairs (simulation.motion_quality, the
same definition as the skating figure) split by what the body is doing.

    python -m training.analysis.skating_phases sit [--model models/sit.onnx] [--trials 128] [--json]

For each group: its share of all contact pairs, the share of its pairs that skate
(over 0.1 m/s), and its share of all the skating pairs. Phases by the root:
walking (horizontal speed over motion_quality.MOVING_SPEED), turning in place
(slower, yaw rate over TURN_RATE), still. Feet: flat (at least FLAT_CORNERS of the
foot box's 8 corners within FLAT_M of the floor) or touching down / lifting off
(fewer: an edge or a corner low, the rest of the sole in the air). The task's
reference clips get the same table (their floor), as the eval's figures do.

Seated (root below SEATED_ROOT_M and slower than SEATED_SPEED) or on foot: the same
pair shares, plus the share of such frames with both feet off the floor (each foot's
lowest corner above motion_quality.CONTACT_M). A penalty on feet sliding within 2 cm
of the floor can be dodged by holding them just above it, and seated that is cheap:
this is where it shows (session 28).
"""
from __future__ import annotations

import json

import numpy as np

from simulation import humanoid as H
from simulation import motion_quality as MQ
from simulation import observations as O

TURN_RATE = 0.5  # rad/s of root yaw: turning in place
SEATED_ROOT_M = 0.75  # a root this low and this slow is seated (standing: ~0.87 m)
SEATED_SPEED = 0.2  # m/s
FLAT_M = 0.005
FLAT_CORNERS = 3  # a flat sole has its 4 bottom corners down; 3 allows a slight roll


def pair_table(sequences, dt: float) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Per contact pair of all sequences: its slide and what root and foot did; and per
    frame: whether the root is seated and whether both feet are off the floor."""
    cols: dict[str, list] = {"slide": [], "root_speed": [], "yaw_rate": [], "flat": [], "seated": []}
    frames: dict[str, list] = {"seated": [], "feet_off": []}
    for qpos in sequences:
        qpos = np.asarray(qpos, dtype=np.float64)
        if len(qpos) < 2:
            continue
        bs = MQ._positions(qpos)
        corners = MQ.foot_corner_positions(bs)
        t, foot, slide = MQ.contact_pairs(corners, dt)
        root_speed = np.linalg.norm(np.diff(qpos[:, :2], axis=0), axis=1) / dt
        yaw_rate = np.abs(np.diff(np.unwrap(O.heading_yaw(bs.rot[:, 0])))) / dt
        flat = (corners[:-1, :, :, 2] < FLAT_M).sum(-1) >= FLAT_CORNERS  # (T-1, 2)
        # a frame's speed is to the next frame; the last frame takes the one before
        seated = (qpos[:, 2] < SEATED_ROOT_M) & (np.r_[root_speed, root_speed[-1:]] < SEATED_SPEED)
        cols["slide"].append(slide)
        cols["root_speed"].append(root_speed[t])
        cols["yaw_rate"].append(yaw_rate[t])
        cols["flat"].append(flat[t, foot])
        cols["seated"].append(seated[t])
        frames["seated"].append(seated)
        frames["feet_off"].append((corners[..., 2].min(axis=2) > MQ.CONTACT_M).all(axis=1))
    return _stacked(cols), _stacked(frames)


def _stacked(columns: dict[str, list]) -> dict[str, np.ndarray]:
    return {k: np.concatenate(v) if v else np.zeros(0) for k, v in columns.items()}


def skating_phases(sequences, dt: float) -> dict:
    pairs, frames = pair_table(sequences, dt)
    skate = pairs["slide"] > MQ.SKATE_SPEED
    walking = pairs["root_speed"] > MQ.MOVING_SPEED
    turning = ~walking & (pairs["yaw_rate"] > TURN_RATE)
    groups = {"walking": walking, "turning in place": turning, "still": ~walking & ~turning,
              "foot flat": pairs["flat"], "foot touching down or lifting off": ~pairs["flat"],
              "seated": pairs["seated"], "on foot": ~pairs["seated"]}
    out = {"contact_pairs": int(skate.size), "skating_ratio": round(float(skate.mean()), 4) if skate.size else None}
    for name, m in groups.items():
        out[name] = {"share_of_pairs": round(float(m.mean()), 4) if m.size else None,
                     "skating_within": round(float(skate[m].mean()), 4) if m.any() else None,
                     "share_of_skating": round(float((skate & m).sum() / max(1, skate.sum())), 4)}
    seated, off = frames["seated"].astype(bool), frames["feet_off"].astype(bool)
    out["both_feet_off"] = {name: round(float(off[m].mean()), 4) if m.any() else None
                            for name, m in (("seated", seated), ("on foot", ~seated))}
    return out


def main(argv: list[str] | None = None) -> int:
    from training.evaluate import analysis_parser, rollouts_beside_reference

    a = analysis_parser(__doc__.split("\n\n")[0]).parse_args(argv)
    result, clips = rollouts_beside_reference(a.task, a.model, a.trials, a.seed, a.seated_db)
    table = {"task": a.task, "trials": a.trials, **skating_phases(result["sequences"], H.CONTROL_DT),
             "reference": skating_phases([m.qpos for m in clips], 1.0 / clips[0].fps)}
    if a.json:
        print(json.dumps(table))
        return 0
    ref = table["reference"]
    print(f"{a.task}: {table['contact_pairs']} contact pairs, skating {table['skating_ratio']} "
          f"(reference clips {ref['skating_ratio']})")
    print(f"{'policy / reference':36s} {'of pairs':>13s} {'skating':>13s} {'of skating':>13s}")
    for name, row in table.items():
        if isinstance(row, dict) and name not in ("reference", "both_feet_off"):
            cells = [f"{row[k] or 0:.3f} / {ref[name][k] or 0:.3f}"
                     for k in ("share_of_pairs", "skating_within", "share_of_skating")]
            print(f"{name:36s} " + " ".join(f"{c:>13s}" for c in cells))
    off, ref_off = table["both_feet_off"], ref["both_feet_off"]
    print("both feet off the floor, share of frames: "
          + ", ".join(f"{k} {off[k] or 0:.3f} / {ref_off[k] or 0:.3f}" for k in off))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
