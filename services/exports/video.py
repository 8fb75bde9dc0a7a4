"""MP4 export: the clip rendered offscreen with MuJoCo (EGL; services/__init__ picks
it) in the scene's own model, encoded as H.264 / yuv420p by ffmpeg so browsers play it.

Camera: a tracking free camera at a fixed elevation. Its look-at is the midpoint of
the character's pelvis and the current step's target (the end of the path being
walked, or the seat of the object to sit on), its distance fits both in the
frame, and its azimuth looks from the side of the line between them; all three are
smoothed with a zero-phase Gaussian over the whole clip (no lag, no jumps when the
target changes). The target is marked by a green disc, the path being walked by a
thin line on the floor. Tall objects (walls) are drawn translucent so they never hide
the character.

Speed (`quality`, see simulation.render): "fast", the default, draws without shadows or
multisampling, with a coarse floor and fewer facets (the same picture otherwise: the
checker stays in place, the walls stay translucent); "full" is the previous look
(shadows, 4x multisampling), several times slower on a CPU. Per clip one renderer
(GL context, mjrContext, scene) draws every frame into one buffer, which goes raw
into ffmpeg's stdin bottom row first (ffmpeg's vflip turns it without a copy), in
blue-green-red order where there is no multisampling (ffmpeg's bgr24 -> yuv420p is
its fast unscaled path; 0.9 dB less RGB PSNR than rgb24's filtered chroma, SSIM
0.979 either way); the path and target markers are rebuilt only when they change.
On one core (Mesa llvmpipe) a 30 s clip at 640x360, 30 fps takes 12-16 s, encode
included, where the previous settings took 130-210 s (bench/bench_video.py).

ffmpeg: the one on PATH, else the binary of the `imageio-ffmpeg` wheel; for "fast"
x264 preset superfast with a 10-frame lookahead and macroblock tree on one thread
(the SSIM of veryfast for 11 % more bytes), for "full" veryfast on two threads.
"""
from __future__ import annotations

import itertools
import math
import os
import shutil
import subprocess
import tempfile
from typing import Any

import numpy as np

from simulation import humanoid as H
from services.exports.common import ExportError, check_clip, frame_times, load_scene, step_targets

DEFAULT_RESOLUTION = (640, 360)
DEFAULT_FPS = 30.0
MAX_PIXELS = 1920 * 1080
ELEVATION_DEG = -22.0
AZIMUTH_OFFSET_DEG = 55.0  # the camera looks this far off the character -> target line
TALL_OBJECT_M = 1.4  # objects whose top is higher are drawn translucent
TRANSLUCENT_ALPHA = 0.28
MAX_TARGET_SPAN_M = 5.0  # a target further away pulls the look-at at most this far
SMOOTH_S = 0.7  # Gaussian sigma of the look-at and distance tracks, seconds
AZIMUTH_SMOOTH_S = 1.2


def ffmpeg_exe() -> str:
    exe = shutil.which("ffmpeg")
    if exe:
        return exe
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except Exception as exc:  # not installed, or no binary for this platform
        raise ExportError("MP4 export needs ffmpeg: install it (apt-get install ffmpeg) or "
                          f"`pip install imageio-ffmpeg` ({exc})") from None


def parse_resolution(res: Any) -> tuple[int, int]:
    """(width, height) from "640x360" or a pair; both even (yuv420p), 32..3840 px."""
    if isinstance(res, str):
        parts = res.lower().replace("×", "x").split("x")
        if len(parts) != 2:
            raise ExportError(f"resolution must look like 640x360, got {res!r}")
        try:
            w, h = int(parts[0]), int(parts[1])
        except ValueError:
            raise ExportError(f"resolution must look like 640x360, got {res!r}") from None
    else:
        try:
            w, h = (int(v) for v in res)
        except (TypeError, ValueError):
            raise ExportError(f"resolution must be (width, height), got {res!r}") from None
    if not (32 <= w <= 3840 and 32 <= h <= 3840) or w * h > MAX_PIXELS * 4:
        raise ExportError(f"resolution {w}x{h} is outside 32..3840 px a side")
    if w % 2 or h % 2:
        raise ExportError(f"resolution {w}x{h}: width and height must be even for H.264 yuv420p")
    return w, h


# ---------------------------------------------------------------------------
# Resampling
# ---------------------------------------------------------------------------


def _slerp_free(q0: np.ndarray, q1: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Normalised linear interpolation of (N, 4) quaternion pairs (short way)."""
    d = (q0 * q1).sum(-1, keepdims=True)
    q1 = np.where(d < 0, -q1, q1)
    q = q0 * (1 - w) + q1 * w
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def resample_qpos(qpos: np.ndarray, t_src: np.ndarray, t_out: np.ndarray) -> np.ndarray:
    """qpos (F, 35) at times t_src, interpolated at t_out (linear; quaternion nlerp)."""
    if len(t_src) == 1:
        return np.repeat(qpos[:1], len(t_out), axis=0)
    i1 = np.clip(np.searchsorted(t_src, t_out, side="right"), 1, len(t_src) - 1)
    i0 = i1 - 1
    w = np.clip((t_out - t_src[i0]) / np.maximum(t_src[i1] - t_src[i0], 1e-12), 0.0, 1.0)[:, None]
    out = qpos[i0] * (1 - w) + qpos[i1] * w
    out[:, 3:7] = _slerp_free(qpos[i0, 3:7], qpos[i1, 3:7], w)
    return out


def output_times(clip, fps: float) -> np.ndarray:
    """Frame times of a video at `fps` covering the clip (first and last frame included)."""
    t = frame_times(clip)
    dur = float(t[-1])
    n = int(math.floor(dur * fps + 1e-6)) + 1
    return np.arange(n) / fps


# ---------------------------------------------------------------------------
# Camera
# ---------------------------------------------------------------------------


def _gauss(x: np.ndarray, sigma_frames: float) -> np.ndarray:
    if sigma_frames <= 0 or x.shape[0] < 2:
        return x
    from scipy.ndimage import gaussian_filter1d

    return gaussian_filter1d(x, sigma_frames, axis=0, mode="nearest")


def camera_track(clip, scene_model=None, aspect: float = 16 / 9, fovy_deg: float = 45.0) -> dict[str, np.ndarray]:
    """Per clip frame: lookat (F, 3), distance (F,), azimuth (F,) degrees, elevation,
    and the raw targets (F, 3; NaN none) with the walked path per frame."""
    f = clip.num_frames
    root = np.asarray(clip.root_pos, float).copy()
    root[:, 2] = np.clip(root[:, 2], 0.3, 1.2)
    target, path_of = step_targets(clip, scene_model)
    has = np.isfinite(target).all(axis=1)
    tgt = np.where(has[:, None], target, root)
    tgt[:, 2] = np.where(has, 0.5, root[:, 2])
    delta = tgt - root
    span = np.linalg.norm(delta[:, :2], axis=1)
    far = span > MAX_TARGET_SPAN_M
    delta[far] *= (MAX_TARGET_SPAN_M / span[far])[:, None]
    span = np.minimum(span, MAX_TARGET_SPAN_M)
    lookat = root + 0.5 * delta
    # Radius of what must be seen: half the span plus the body (head to feet).
    radius = 0.5 * span + 1.1
    half_v = math.radians(fovy_deg) / 2
    half_h = math.atan(math.tan(half_v) * aspect)
    distance = radius / math.sin(min(half_v, half_h))
    # Direction of view: across the character -> target line, or across the heading.
    from simulation.observations import heading_yaw, quat_to_mat

    heading = heading_yaw(quat_to_mat(clip.root_quat))
    line = np.where(span > 1.0, np.arctan2(delta[:, 1], delta[:, 0]), np.nan)
    # Hold the last good line direction while the target is close; heading before any.
    base = np.empty(f)
    last = None
    for i in range(f):
        if np.isfinite(line[i]):
            last = line[i]
        base[i] = last if last is not None else heading[i]
    base = np.unwrap(base)
    az = np.degrees(base) + AZIMUTH_OFFSET_DEG
    fps = float(clip.fps)
    return {
        "lookat": _gauss(lookat, SMOOTH_S * fps),
        "distance": _gauss(distance, SMOOTH_S * fps),
        "azimuth": _gauss(az, AZIMUTH_SMOOTH_S * fps),
        "elevation": np.full(f, ELEVATION_DEG),
        "target": target,
        "path_of": path_of,
    }


# ---------------------------------------------------------------------------
# Rendering
# ---------------------------------------------------------------------------


def _render_model(scene):
    """A private copy of the scene's model (the cached one is shared and read-only)."""
    import copy

    if scene is not None:
        from simulation.scene_model import build_scene_model

        sm = build_scene_model(scene)
        model = copy.copy(sm.model)
        geom_object = sm.geom_object
    else:
        sm = None
        model = H.build_model()
        geom_object = np.where(model.geom_bodyid > 0, -2, -1)
    # Translucent tall objects: the top of each object geom's bounding box.
    for gi in np.flatnonzero(geom_object >= 0):
        aabb = model.geom_aabb[gi]
        top = model.geom_pos[gi, 2] + aabb[2] + aabb[5]
        if top > TALL_OBJECT_M:
            model.geom_rgba[gi, 3] = TRANSLUCENT_ALPHA
    return model, sm


_IDENTITY = np.eye(3).ravel()
_ZERO3 = np.zeros(3)
_PATH_RGBA = np.array([0.15, 0.45, 0.95, 0.8], np.float32)
_DISC_RGBA = np.array([0.1, 0.8, 0.25, 0.65], np.float32)
_BALL_RGBA = np.array([0.1, 0.8, 0.25, 0.7], np.float32)
_DISC_SIZE = np.array([0.2, 0.004, 0.0])
_BALL_SIZE = np.array([0.05, 0.05, 0.05])


def _add_markers(scn, target: np.ndarray | None, segments: list | None) -> None:
    """The walked path (`segments`: (from, to) points on the floor) and the target."""
    import mujoco

    if segments:
        for a, b in segments:
            if scn.ngeom >= scn.maxgeom:
                break
            g = scn.geoms[scn.ngeom]
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CAPSULE, _ZERO3, _ZERO3, _IDENTITY, _PATH_RGBA)
            mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_CAPSULE, 0.012, a, b)
            scn.ngeom += 1
    if target is not None and np.isfinite(target).all() and scn.ngeom < scn.maxgeom:
        if target[2] < 0.05:  # a place on the floor: a disc
            mujoco.mjv_initGeom(scn.geoms[scn.ngeom], mujoco.mjtGeom.mjGEOM_CYLINDER, _DISC_SIZE,
                                np.array([target[0], target[1], 0.005]), _IDENTITY, _DISC_RGBA)
        else:  # a seat: a small ball just above it
            mujoco.mjv_initGeom(scn.geoms[scn.ngeom], mujoco.mjtGeom.mjGEOM_SPHERE, _BALL_SIZE,
                                np.array([target[0], target[1], target[2] + 0.08]), _IDENTITY, _BALL_RGBA)
        scn.ngeom += 1


def _path_segments(clip) -> list[list[tuple[np.ndarray, np.ndarray]]]:
    """Per clip path its (from, to) segment end points, 12 mm above the floor."""
    out = []
    for p in clip.paths:
        pts = np.asarray(p.get("points", []), float).reshape(-1, 2)
        out.append([(np.array([a[0], a[1], 0.012]), np.array([b[0], b[1], 0.012])) for a, b in zip(pts[:-1], pts[1:])])
    return out


def _raw_frames(clip, scene: Any, resolution: Any, fps: float, frames: Any, markers: bool, shadows: bool | None,
                quality: str, bgr: bool = False, order: list | None = None):
    """Yield (index, buffer): the frame drawn into one reused (H, W, 3) buffer,
    bottom row first (OpenGL's order). Everything per clip is set up once. `bgr`:
    blue, green, red if the renderer can (the channel order goes into `order`)."""
    import mujoco

    from simulation.render import FrameRenderer, check_quality

    clip = check_clip(clip)
    w, h = parse_resolution(resolution)
    fps = float(fps)
    if not (math.isfinite(fps) and 1.0 <= fps <= 120.0):
        raise ExportError(f"fps must be between 1 and 120, got {fps!r}")
    try:
        quality = check_quality(quality)
    except ValueError as exc:
        raise ExportError(str(exc)) from None
    scene = load_scene(scene)
    model, sm = _render_model(scene)
    model.vis.headlight.ambient[:] = (0.35, 0.35, 0.35)
    model.vis.headlight.diffuse[:] = (0.45, 0.45, 0.45)
    t_src = frame_times(clip)
    t_out = output_times(clip, fps)
    qpos = resample_qpos(clip.qpos, t_src, t_out)
    track = camera_track(clip, sm, aspect=w / h, fovy_deg=float(model.vis.global_.fovy))
    # Camera and marker tracks at the output times.
    def at(x):
        return np.stack([np.interp(t_out, t_src, x[:, k]) for k in range(x.shape[1])], axis=1) if x.ndim == 2 \
            else np.interp(t_out, t_src, x)

    lookat, dist, az = at(track["lookat"]), at(track["distance"]), at(track["azimuth"])
    nearest = np.clip(np.searchsorted(t_src, t_out - 0.5 / clip.fps), 0, len(t_src) - 1)
    target, path_of = track["target"], track["path_of"]
    segments = _path_segments(clip) if markers else []
    idx = range(len(t_out)) if frames is None else [int(i) for i in frames if 0 <= int(i) < len(t_out)]
    data = mujoco.MjData(model)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.elevation = ELEVATION_DEG
    kinematics = mujoco.mj_kinematics
    qpos_view = data.qpos[:H.QPOS_SIZE]
    with FrameRenderer(model, w, h, quality=quality, shadows=shadows, bgr=bgr) as renderer:
        if order is not None:
            order.append(renderer.order)
        scn = renderer.scene
        last_key, last_n = None, 0
        for i in idx:
            qpos_view[:] = qpos[i]
            kinematics(model, data)
            cam.lookat[:] = lookat[i]
            cam.distance = dist[i]
            cam.azimuth = az[i]
            renderer.update(data, cam)
            if markers:
                # mjv_updateScene writes only the geoms it counts: the markers of the
                # previous frame are still there past them, and are reused while the
                # path and target stay (building them is most of the Python per frame).
                k = nearest[i]
                pi = int(path_of[k])
                key = (scn.ngeom, pi, target[k].tobytes())
                if key == last_key:
                    scn.ngeom += last_n
                else:
                    _add_markers(scn, target[k], segments[pi] if pi >= 0 else None)
                    last_key, last_n = key, scn.ngeom - key[0]
            yield i, renderer.render()


def render_clip(clip, scene: Any = None, resolution: Any = DEFAULT_RESOLUTION, fps: float = DEFAULT_FPS,
                frames: Any = None, markers: bool = True, shadows: bool | None = None, quality: str = "fast"):
    """Yield RGB frames (H, W, 3) uint8 of the clip rendered in the scene, at `fps`
    (resampled from the clip's own rate). `frames`: only these output frame indices.
    `quality`: "fast" (no shadows, no multisampling; see simulation.render) or "full"
    (shadows, 4x multisampling); `shadows` overrides the quality's choice."""
    gen = _raw_frames(clip, scene, resolution, fps, frames, markers, shadows, quality)
    try:
        for _, buf in gen:
            yield buf[::-1].copy()
    finally:
        gen.close()


# x264 per quality: "fast" is preset superfast with veryfast's 10-frame lookahead and
# macroblock tree (superfast alone turns both off and doubles the file): the same
# SSIM as veryfast (0.979 on a living-room clip) for 11 % more bytes and a third less
# CPU; one thread. "full" is the previous encoder: veryfast on two threads.
ENCODERS = {"fast": ("superfast", "rc-lookahead=10:mbtree=1", 1), "full": ("veryfast", None, 2)}


def _ffmpeg_command(exe: str, w: int, h: int, fps: float, out: str, crf: int, preset: str, threads: int,
                    x264_params: str | None = None, pix_fmt: str = "rgb24") -> list[str]:
    """ffmpeg reading raw frames (rgb24 or bgr24), bottom row first, from stdin (vflip
    turns them the right way up without a copy), writing H.264 yuv420p, +faststart."""
    return [exe, "-hide_banner", "-loglevel", "error", "-nostdin", "-y", "-threads", str(threads),
            "-filter_threads", str(threads), "-f", "rawvideo", "-pix_fmt", pix_fmt, "-s", f"{w}x{h}",
            "-framerate", f"{float(fps):g}", "-i", "pipe:0", "-an", "-vf", "vflip", "-c:v", "libx264",
            "-preset", preset, *(["-x264-params", x264_params] if x264_params else []), "-crf", str(int(crf)),
            "-threads", str(threads), "-pix_fmt", "yuv420p", "-movflags", "+faststart", out]


def _grow_pipe(f, size: int) -> None:
    """Let the pipe hold a whole frame, up to 1 MiB (Linux's default limit for
    unprivileged processes): fewer wake-ups of the writer and of ffmpeg."""
    try:
        import fcntl

        fcntl.fcntl(f.fileno(), getattr(fcntl, "F_SETPIPE_SZ", 1031), min(int(size), 1 << 20))
    except (OSError, ImportError, ValueError):
        pass


def clip_to_mp4(clip, scene: Any = None, resolution: Any = DEFAULT_RESOLUTION, fps: float = DEFAULT_FPS,
                crf: int = 23, preset: str | None = None, quality: str = "fast", threads: int | None = None,
                shadows: bool | None = None) -> bytes:
    """The clip as an H.264 MP4 (yuv420p, +faststart) of `resolution` at `fps`.

    Frames go raw through ffmpeg's stdin (no images on disk), drawn by one renderer
    for the whole clip into one buffer. `quality` "fast" (the default: no shadows, no
    multisampling, x264 preset "superfast" with a 10-frame lookahead on one thread)
    or "full" (the previous look and encoder: shadows, 4x multisampling, preset
    "veryfast" on 2 threads); `preset` and `threads` override the encoder's."""
    from simulation.render import check_quality

    w, h = parse_resolution(resolution)
    try:
        quality = check_quality(quality)
    except ValueError as exc:
        raise ExportError(str(exc)) from None
    enc_preset, x264_params, enc_threads = ENCODERS[quality]
    if preset and preset != enc_preset:
        x264_params = None  # the lookahead settings belong to the default preset
    preset = preset or enc_preset
    threads = int(threads) if threads else enc_threads
    exe = ffmpeg_exe()
    # BGR where the renderer can: ffmpeg's bgr24 -> yuv420p conversion is the faster one.
    order: list[str] = []
    frames = _raw_frames(clip, scene, (w, h), fps, None, True, shadows, quality, bgr=True, order=order)
    with tempfile.TemporaryDirectory(prefix="interscene-mp4-") as d:
        out = os.path.join(d, "clip.mp4")
        try:
            first = next(frames, None)  # sets up the renderer (and checks the options) before ffmpeg starts
            if first is None:
                raise ExportError("the clip has no frames to render")
            pix_fmt = "bgr24" if order and order[0] == "bgr" else "rgb24"
            proc = subprocess.Popen(_ffmpeg_command(exe, w, h, fps, out, crf, preset, threads, x264_params, pix_fmt),
                                    stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                    bufsize=0)
        except BaseException:
            frames.close()
            raise
        _grow_pipe(proc.stdin, w * h * 3)
        write = proc.stdin.write
        try:
            for _, buf in itertools.chain((first,), frames):
                view = memoryview(buf).cast("B")
                while view:  # an unbuffered pipe may take part of a frame
                    n = write(view)
                    view = view[n:]
            proc.stdin.close()
        except BrokenPipeError:  # ffmpeg stopped: its message says why
            try:
                proc.stdin.close()
            except OSError:
                pass
        except BaseException:
            proc.kill()
            proc.wait()
            raise
        finally:
            frames.close()
        err = proc.stderr.read().decode(errors="replace")
        proc.stderr.close()
        if proc.wait() != 0:
            raise ExportError(f"ffmpeg failed ({proc.returncode}): {err.strip()[-800:]}")
        with open(out, "rb") as fh:
            return fh.read()


def contact_sheet(clip, scene: Any = None, count: int = 8, resolution: Any = (320, 180), columns: int = 4,
                  fps: float = DEFAULT_FPS, quality: str = "fast") -> np.ndarray:
    """`count` evenly spaced frames of the video as one image (for looking at a clip)."""
    from simulation.render import contact_sheet as sheet

    clip = check_clip(clip)
    n = len(output_times(clip, fps))
    picks = np.unique(np.linspace(0, n - 1, max(1, count)).round().astype(int))
    images = list(render_clip(clip, scene, resolution, fps, frames=picks, quality=quality))
    return sheet(images, columns=columns)


__all__ = ["clip_to_mp4", "render_clip", "contact_sheet", "camera_track", "ffmpeg_exe", "parse_resolution",
           "resample_qpos", "output_times", "DEFAULT_RESOLUTION", "DEFAULT_FPS"]
