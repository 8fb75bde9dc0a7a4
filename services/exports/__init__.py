"""Clip exports shared by the API and the CLI: BVH, glTF binary (GLB), MP4.

- `export_bytes(clip, scene, fmt, **options) -> bytes` for fmt in npz | json | bvh | glb | mp4
- `write_formats(clip, scene, out_dir, formats, **options) -> {fmt: path}` writes clip.<fmt>
- `export_cli(...)`: `interscene export CLIP.npz --format bvh|glb|mp4|json|npz [--scene SCENE.json]
  [-o OUT] [--resolution 640x360] [--fps 30] [--quality fast|full]`

Options: bvh `scale` (1 = metres, 100 = centimetres); glb `floor` (bool); mp4
`resolution` ("640x360" or (w, h)), `fps` and `quality` ("fast", the default: no
shadows or multisampling; "full": shadows and 4x multisampling, several times slower
on a CPU). The scene (services.schemas.Scene, a
dict, JSON or a path; may be None) adds the objects to GLB and MP4; BVH ignores it.

Axes, units and rotation order (BVH and GLB alike): y up, metres. Our world is z up
with the character facing +x; a point (x, y, z) of ours is (x, z, -y) in the files
(a -90 degree turn about x, the turn Blender itself makes between z up and glTF's
y up), so the character faces +X with its left towards -Z, and Blender's importers
with their default settings place everything back at our world coordinates.
BVH channels are `Xrotation Zrotation Yrotation` (root: positions first), degrees,
composed in that order; they hold our hinge angles exactly: a body's hinges
Rx(a) Ry(b) Rz(c) become X = a, Z = -b, Y = c. GLB animates each body node's
rotation (unit quaternions) and the pelvis translation, LINEAR, one key per frame.
See services/exports/bvh.py and gltf.py for the details.
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Iterable

from services.exports.common import (CLIP_FORMATS, EXPORT_FORMATS, FORMATS, MEDIA_TYPES, ExportError, clip_from_qpos,
                                     load_clip, load_scene)


def export_bytes(clip, scene: Any, fmt: str, **options: Any) -> bytes:
    """The clip in one format as bytes (see the module docstring for the options)."""
    fmt = str(fmt).lower()
    if fmt == "npz":
        return clip.to_npz_bytes()
    if fmt == "json":
        return clip.to_json_bytes()
    if fmt == "bvh":
        from services.exports.bvh import clip_to_bvh

        return clip_to_bvh(clip, scale=options.get("scale", 1.0)).encode()
    if fmt == "glb":
        from services.exports.gltf import clip_to_glb

        return clip_to_glb(clip, scene, floor=options.get("floor", True))
    if fmt == "mp4":
        from services.exports.video import DEFAULT_FPS, DEFAULT_RESOLUTION, clip_to_mp4

        return clip_to_mp4(clip, scene, resolution=options.get("resolution") or DEFAULT_RESOLUTION,
                           fps=options.get("fps") or DEFAULT_FPS, quality=options.get("quality") or "fast")
    raise ExportError(f"unknown format {fmt!r}; one of {', '.join(FORMATS)}")


def _formats(formats: str | Iterable[str]) -> list[str]:
    items = formats.split(",") if isinstance(formats, str) else list(formats)
    out = []
    for f in items:
        f = str(f).strip().lower()
        if not f:
            continue
        if f not in FORMATS:
            raise ExportError(f"unknown format {f!r}; one of {', '.join(FORMATS)}")
        if f not in out:
            out.append(f)
    return out


def write_formats(clip, scene: Any, out_dir: str | Path, formats: str | Iterable[str], **options: Any) -> dict:
    """Write clip.<fmt> into out_dir for each format; returns {fmt: path}. `clip` may
    also be npz/JSON bytes. The scene is loaded once for all formats."""
    if isinstance(clip, (bytes, bytearray)):
        clip = load_clip(clip)
    fmts = _formats(formats)
    scene = load_scene(scene)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = {}
    for fmt in fmts:
        p = out / f"clip.{fmt}"
        p.write_bytes(export_bytes(clip, scene, fmt, **options))
        written[fmt] = p
    return written


def export_cli(clip_path: str, fmt: str, scene_path: str | None = None, out: str | None = None,
               resolution: str = "640x360", fps: float = 30.0, quiet: bool = False, quality: str = "fast") -> int:
    """`interscene export`: 0 written, 2 bad input (unreadable clip/scene, bad options),
    3 the export itself failed (e.g. no ffmpeg)."""
    import time

    err = sys.stderr
    fmt = str(fmt).lower()
    if fmt not in FORMATS:
        print(f"error: --format: one of {', '.join(FORMATS)}", file=err)
        return 2
    try:
        clip = load_clip(clip_path)
    except (OSError, ValueError, KeyError) as exc:
        print(f"error: {clip_path}: cannot read the clip: {exc}", file=err)
        return 2
    try:
        scene = load_scene(scene_path) if scene_path else None
    except Exception as exc:  # OSError, JSON or validation errors
        print(f"error: {scene_path}: cannot read the scene: {exc}", file=err)
        return 2
    src = Path(clip_path)
    dest = Path(out) if out else src.with_suffix(f".{fmt}")
    if dest.is_dir():
        dest = dest / f"{src.stem}.{fmt}"
    if dest.resolve() == src.resolve():
        print(f"error: -o {dest} is the input clip itself", file=err)
        return 2
    t0 = time.perf_counter()
    try:
        data = export_bytes(clip, scene, fmt, resolution=resolution, fps=fps, quality=quality)
    except ExportError as exc:
        print(f"error: {exc}", file=err)
        return 2 if any(k in str(exc) for k in ("resolution", "fps", "quality")) else 3
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_bytes(data)
    if not quiet:
        print(f"wrote {dest} ({len(data) / 1e6:.2f} MB, {clip.num_frames} frames, "
              f"{time.perf_counter() - t0:.1f} s)", file=err)
    return 0


__all__ = ["export_bytes", "write_formats", "export_cli", "clip_from_qpos", "load_clip", "load_scene",
           "ExportError", "FORMATS", "EXPORT_FORMATS", "CLIP_FORMATS", "MEDIA_TYPES"]
