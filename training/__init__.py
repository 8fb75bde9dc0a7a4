"""Training: reference motions, the batched MuJoCo environment, AMP + PPO, export."""
import services  # noqa: F401  (chooses MuJoCo's headless GL backend before mujoco loads)
