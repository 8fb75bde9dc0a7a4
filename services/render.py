"""Offscreen rendering of clips with mujoco.Renderer (EGL by default, see services/__init__)."""
from __future__ import annotations

import numpy as np


def render_frames(model, qpos_frames: np.ndarray, width: int = 480, height: int = 360,
                  distance: float = 3.2, elevation: float = -15.0, azimuth: float = 120.0,
                  lookat: np.ndarray | None = None) -> list[np.ndarray]:
    """RGB images of the model posed at each qpos; the camera follows the root unless
    `lookat` pins it (a point, or one point per frame)."""
    import mujoco

    if lookat is not None:
        lookat = np.broadcast_to(np.asarray(lookat, dtype=float), (len(qpos_frames), 3))

    data = mujoco.MjData(model)
    frames = []
    with mujoco.Renderer(model, height, width) as renderer:
        cam = mujoco.MjvCamera()
        cam.distance, cam.elevation, cam.azimuth = distance, elevation, azimuth
        for q in qpos_frames:
            data.qpos[: len(q)] = q
            mujoco.mj_forward(model, data)
            cam.lookat[:] = lookat[len(frames)] if lookat is not None else (q[0], q[1], 0.8)
            renderer.update_scene(data, cam)
            frames.append(renderer.render().copy())
    return frames


def contact_sheet(images: list[np.ndarray], columns: int = 6) -> np.ndarray:
    h, w, _ = images[0].shape
    rows = (len(images) + columns - 1) // columns
    sheet = np.full((rows * h, columns * w, 3), 255, dtype=np.uint8)
    for i, img in enumerate(images):
        r, c = divmod(i, columns)
        sheet[r * h:(r + 1) * h, c * w:(c + 1) * w] = img
    return sheet


def save_png(image: np.ndarray, path) -> None:
    """Write an RGB uint8 image as PNG (zlib only, no imaging library needed)."""
    import struct
    import zlib

    h, w, _ = image.shape
    raw = b"".join(b"\x00" + image[y].tobytes() for y in range(h))

    def chunk(tag: bytes, payload: bytes) -> bytes:
        return (struct.pack(">I", len(payload)) + tag + payload
                + struct.pack(">I", zlib.crc32(tag + payload) & 0xFFFFFFFF))

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)
