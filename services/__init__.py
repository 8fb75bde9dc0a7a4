"""Shared contracts of the InterScene server: schemas, config, errors, queue,
storage, webhooks, quotas, batches and exports. The simulation itself (character,
observations, geometry, scene model, clips) is in simulation/."""
import simulation  # noqa: F401  (chooses MuJoCo's OpenGL backend before anything imports mujoco)
