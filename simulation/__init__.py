"""The simulation core: everything that must be the same in training and in serving.

The character (`humanoid`), the observation and AMP features (`observations`),
furniture and user meshes as geometry (`furniture`, `meshes`), one MuJoCo model of a
scene (`scene_model`), the control step (`control`), motion clips (`motion`, `clip`),
the motion-quality figures (`motion_quality`) and the offscreen renderer (`render`).
`worker/`, `training/` and `bench/` import it; it imports nothing of ours but the two
leaf contracts `services.errors` and `services.config`.
"""
import os

# MuJoCo picks its OpenGL backend when first imported: choose headless EGL before
# any module of ours imports it (override with MUJOCO_GL=osmesa where EGL is missing).
os.environ.setdefault("MUJOCO_GL", "egl")
