"""Shared contracts of the InterScene server: schemas, queue, storage, config, the
character, observations and motion clips."""
import os

# MuJoCo picks its OpenGL backend when first imported: choose headless EGL before
# any module of ours imports it (override with MUJOCO_GL=osmesa where EGL is missing).
os.environ.setdefault("MUJOCO_GL", "egl")
