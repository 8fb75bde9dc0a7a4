"""Offscreen rendering of clips with MuJoCo (EGL by default, see simulation/__init__).

`FrameRenderer` is the renderer of the MP4 export: one GL context, one mjrContext
and one mjvScene for a whole clip, each frame read into one reused buffer. Its
`quality`:

- "fast" (default): no shadows, no multisampling, an offscreen buffer of exactly the
  frame's size, spheres/capsules with 16x8 facets, one quad per box face, infinite
  floor planes drawn as 16 huge quads instead of MuJoCo's 200x200 grid (the same
  picture: the floor's texture mapping is kept), no reflectance (reflections are off
  in both qualities, but MuJoCo still blends a reflective floor) and bilinear (not
  trilinear) texture filtering. On a CPU (Mesa llvmpipe) the grid floor alone costs
  more than the whole scene drawn this way; docs/perf/mp4_export.md has the figures.
- "full": the model's own settings (its shadow map, 4x multisampling, tessellation)
  with shadows on: the look of the exports before the fast path.
"""
from __future__ import annotations

import numpy as np

QUALITIES = ("fast", "full")
FAST_SLICES, FAST_STACKS, FAST_QUADS = 16, 8, 1
FAST_PLANE_CELLS = 4  # an infinite plane becomes this x this quads (MuJoCo adds an empty edge row)


def check_quality(quality) -> str:
    q = str(quality or "fast").lower()
    if q not in QUALITIES:
        raise ValueError(f"quality must be one of {', '.join(QUALITIES)}, got {quality!r}")
    return q


def _finite_floor(model) -> None:
    """Infinite planes (a size of 0) -> planes reaching past the far clip plane with a
    coarse grid. MuJoCo draws an infinite plane as a 200 x 200 grid of quads (80,000
    triangles through llvmpipe's vertex pipeline every frame); this is the same
    surface in 16. The texture keeps its density and its place: for a finite plane
    MuJoCo divides the material's texrepeat by the plane's size (unless texuniform),
    so it is multiplied by it here (only where the material is the plane's alone),
    and the half size is a whole number of texture periods, since a finite plane's
    texture starts at its edge. tests/test_exports.py checks the picture against
    the grid's."""
    import mujoco

    planes = np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_PLANE)
    if not len(planes):
        return
    reach = 1.05 * float(model.vis.map.zfar) * float(model.stat.extent)
    for gi in planes:
        size = model.geom_size[gi]
        infinite = size[:2] <= 0
        if not infinite.any():
            continue
        mat = int(model.geom_matid[gi])
        repeat = model.mat_texrepeat[mat].astype(float) if mat >= 0 else np.zeros(2)
        if mat >= 0 and not model.mat_texuniform[mat] and (model.geom_matid == mat).sum() > 1:
            continue  # a shared material: leave this plane as it is
        # A finite plane's texture starts at its edge: a half size of whole texture
        # periods (2 / texrepeat metres) keeps the infinite plane's pattern in place.
        half = np.full(2, reach)
        period = np.where(repeat > 0, 2.0 / np.maximum(repeat, 1e-9), 0.0)
        half = np.where(period > 0, np.ceil(reach / np.where(period > 0, period, 1.0)) * period, half)
        if mat >= 0 and not model.mat_texuniform[mat]:
            model.mat_texrepeat[mat] = np.where(infinite, repeat * half, repeat)
        size[:2] = np.where(infinite, half, size[:2])
        size[2] = max(float(size[2]), float(half.max()) / FAST_PLANE_CELLS)


def tune_model(model, width: int, height: int, quality: str = "fast") -> None:
    """Set a (private) model's visual options for offscreen frames of width x height."""
    quality = check_quality(quality)
    g, q = model.vis.global_, model.vis.quality
    if quality == "fast":
        g.offwidth, g.offheight = int(width), int(height)  # nothing to clear but the frame
        q.offsamples = 0
        q.numslices = min(int(q.numslices), FAST_SLICES)
        q.numstacks = min(int(q.numstacks), FAST_STACKS)
        q.numquads = min(int(q.numquads), FAST_QUADS)
        # Reflections are never drawn here, but MuJoCo still blends a reflective
        # geom (GL_ONE, GL_ONE onto the cleared frame: the same picture) and draws it
        # before the rest; without reflectance the floor is a plain opaque geom.
        model.mat_reflectance[:] = 0
        _finite_floor(model)
    else:
        g.offwidth = max(int(g.offwidth), int(width))
        g.offheight = max(int(g.offheight), int(height))


class FrameRenderer:
    """Offscreen frames of one model: the GL context, mjrContext and scene are made
    once and reused; `render` reads each frame into the same (height, width, 3)
    buffer, bottom row first (OpenGL's order: `render(...)[::-1]` is the picture).
    `bgr=True` reads blue, green, red (`self.order`), which ffmpeg converts to YUV
    by a faster path than RGB; without multisampling only ("fast"), else RGB.

    The model should be a private copy: `tune_model` (called here) changes it."""

    def __init__(self, model, width: int, height: int, quality: str = "fast", shadows: bool | None = None,
                 max_geom: int = 10000, bgr: bool = False):
        import mujoco
        from mujoco.rendering.classic import gl_context

        self.quality = check_quality(quality)
        self.width, self.height = int(width), int(height)
        tune_model(model, self.width, self.height, self.quality)
        self.model = model
        self._gl = None
        self._con = None
        self._gl = gl_context.GLContext(self.width, self.height)
        self._make_current = self._gl.make_current
        self._make_current()
        self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150.value)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._con)
        if self.quality == "fast":
            self._bilinear_textures()
        self.scene = mujoco.MjvScene(model, maxgeom=max_geom)
        self.option = mujoco.MjvOption()
        self._perturb = mujoco.MjvPerturb()
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._catmask = mujoco.mjtCatBit.mjCAT_ALL.value
        self.shadows = (self.quality == "full") if shadows is None else bool(shadows)
        self.buffer = np.empty((self.height, self.width, 3), np.uint8)
        self._update, self._render, self._read = mujoco.mjv_updateScene, mujoco.mjr_render, mujoco.mjr_readPixels
        self._flag_shadow = int(mujoco.mjtRndFlag.mjRND_SHADOW)
        self._flag_reflection = int(mujoco.mjtRndFlag.mjRND_REFLECTION)
        self.order = "rgb"
        if bgr and int(self._con.offSamples) == 0:
            self._read_bgr()

    def _read_bgr(self) -> None:
        """Read with glReadPixels(GL_BGR) straight from the offscreen framebuffer (what
        mjr_readPixels does without multisampling, in the other channel order)."""
        try:
            from OpenGL import GL
        except Exception:  # PyOpenGL missing: mjr_readPixels, RGB
            return
        fbo = int(self._con.offFBO)
        w, h, buf = self.width, self.height, self.buffer

        def read(_buf, _depth, _rect, _con):
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, fbo)
            GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0)
            GL.glReadPixels(0, 0, w, h, GL.GL_BGR, GL.GL_UNSIGNED_BYTE, buf)

        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        self._read = read
        self.order = "bgr"

    def _bilinear_textures(self) -> None:
        """GL_LINEAR_MIPMAP_NEAREST for 2D textures (MuJoCo sets trilinear): half the
        texel reads where the floor covers most of the frame."""
        try:
            from OpenGL import GL
        except Exception:  # PyOpenGL missing: keep MuJoCo's filtering
            return
        import mujoco

        for i in range(int(self._con.ntexture)):
            if int(self.model.tex_type[i]) == int(mujoco.mjtTexture.mjTEXTURE_2D):
                GL.glBindTexture(GL.GL_TEXTURE_2D, int(self._con.texture[i]))
                GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_NEAREST)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)

    def update(self, data, camera) -> None:
        """Build the scene of `data` seen from `camera` (add geoms to `self.scene` after)."""
        scn = self.scene
        self._update(self.model, data, self.option, self._perturb, camera, self._catmask, scn)
        scn.flags[self._flag_shadow] = self.shadows
        scn.flags[self._flag_reflection] = False

    def render(self) -> np.ndarray:
        """Draw the scene and read it into `self.buffer` (bottom row first)."""
        if self._con is None:
            raise RuntimeError("render after close")
        self._make_current()  # another context may have been used between frames (microseconds)
        self._render(self._rect, self.scene, self._con)
        self._read(self.buffer, None, self._rect, self._con)
        return self.buffer

    def close(self) -> None:
        if self._con is not None:
            if self._gl is not None:
                self._gl.make_current()
            self._con.free()
            self._con = None
        if self._gl is not None:
            self._gl.free()
            self._gl = None

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass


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
