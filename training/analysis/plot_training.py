"""The motion prior through a run: D(reference), D(policy) and the style reward
against env-steps, from a run's log.jsonl, as a PNG (Pillow only).

    python -m training.analysis.plot_training training/runs/follow_style/log.jsonl \\
        --out docs/figures/follow_style_prior.png [--from-steps 53e6]

The discriminator's least-squares targets are +1 (reference) and -1 (policy), so
D(reference) near +1 with D(policy) near -1 is a discriminator that tells them apart
perfectly; the style reward max(0, 1 - 0.25 (D - 1)^2) is then near 0.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

SERIES = (("disc_demo", "D(reference)", (40, 110, 200)), ("disc_policy", "D(policy)", (200, 70, 50)),
          ("style_reward", "style reward", (40, 150, 60)), ("task_reward", "task reward", (130, 130, 130)))
SIZE = (960, 420)
MARGIN = (70, 20, 20, 50)  # left, top, right, bottom


def read_log(path: Path, from_steps: float = 0.0) -> list[dict]:
    rows = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    return [r for r in rows if r.get("env_steps", 0) >= from_steps]


def smooth(values: list[float], window: int) -> list[float]:
    """Trailing mean over `window` rows (the log is one row per iteration: noisy)."""
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def plot(rows: list[dict], out: Path, title: str, window: int = 20) -> None:
    from PIL import Image, ImageDraw

    img = Image.new("RGB", SIZE, "white")
    draw = ImageDraw.Draw(img)
    left, top, right, bottom = MARGIN[0], MARGIN[1], SIZE[0] - MARGIN[2], SIZE[1] - MARGIN[3]
    steps = [r["env_steps"] for r in rows]
    x0, x1 = min(steps), max(steps)
    y0, y1 = -1.1, 1.1

    def at(x: float, y: float) -> tuple[float, float]:
        return (left + (x - x0) / max(x1 - x0, 1) * (right - left), bottom - (y - y0) / (y1 - y0) * (bottom - top))

    for y in (-1.0, -0.5, 0.0, 0.5, 1.0):
        draw.line([at(x0, y), at(x1, y)], fill=(225, 225, 225))
        draw.text((8, at(x0, y)[1] - 6), f"{y:+.1f}", fill="black")
    for i in range(5):
        x = x0 + (x1 - x0) * i / 4
        draw.text((at(x, y0)[0] - 20, bottom + 8), f"{x / 1e6:.1f}M", fill="black")
    draw.rectangle([left, top, right, bottom], outline="black")
    for k, (key, label, colour) in enumerate(SERIES):
        # An overlapped run's first iteration after a start has collected but not learned.
        learned = [r for r in rows if key in r]
        values = smooth([float(r[key]) for r in learned], window)
        draw.line([at(r["env_steps"], y) for r, y in zip(learned, values)], fill=colour, width=2)
        draw.text((left + 10 + 150 * k, bottom + 28), label, fill=colour)
    draw.text((left + 10, top + 6), f"{title} (mean of {window} iterations)", fill="black")
    out.parent.mkdir(parents=True, exist_ok=True)
    img.save(out, optimize=True)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("log", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--from-steps", type=float, default=0.0)
    p.add_argument("--title", default=None)
    a = p.parse_args(argv)
    rows = read_log(a.log, a.from_steps)
    if not rows:
        raise SystemExit(f"{a.log}: no rows from {a.from_steps:g} env-steps")
    plot(rows, a.out, a.title or str(a.log))
    print(f"wrote {a.out} ({len(rows)} iterations)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
