"""ONNX export of trained actors (their manifest entries: worker.policy.register_policy).

The exported graph takes raw observations (normalisation baked in) and returns the
action mean in [-1, 1] units; the manifest records the observation layout and the
action mapping so the worker can refuse a policy that doesn't fit its code.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import torch


MODELS_DIR = Path(__file__).resolve().parent.parent / "models"


class _Export(torch.nn.Module):
    def __init__(self, actor):
        super().__init__()
        self.actor = actor

    def forward(self, obs):
        return torch.clamp(self.actor(obs), -1.0, 1.0)


def export_actor(actor, obs_dim: int, path: Path, check_samples: int = 256) -> float:
    """Write the actor as ONNX and return the max abs difference to PyTorch."""
    import onnxruntime as ort

    actor = actor.eval()
    wrapper = _Export(actor)
    dummy = torch.zeros(1, obs_dim)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.onnx")
    torch.onnx.export(wrapper, dummy, tmp, input_names=["obs"], output_names=["action"],
                      dynamic_axes={"obs": {0: "batch"}, "action": {0: "batch"}},
                      opset_version=17, dynamo=False)
    sess = ort.InferenceSession(str(tmp), providers=["CPUExecutionProvider"])
    x = (torch.randn(check_samples, obs_dim) * 3.0).float()
    with torch.no_grad():
        ref = wrapper(x).numpy()
    got = sess.run(None, {"obs": x.numpy()})[0]
    diff = float(np.abs(ref - got).max())
    if diff > 1e-4:
        raise RuntimeError(f"ONNX export of {path.name} differs from PyTorch by {diff:.2e}")
    tmp.replace(path)
    actor.train()
    return diff


def export_checkpoint(checkpoint: Path, path: Path) -> dict:
    """Write the actor of a run's checkpoint as ONNX at `path`; returns the manifest
    info of that training state (iteration, env-steps, hours, export check, and the
    recipe file the run came from when its checkpoint names one)."""
    from training.ppo_amp import load_actor

    actor = load_actor(checkpoint)
    diff = export_actor(actor, actor.net[0].weight.shape[1], path)
    ckpt = torch.load(checkpoint, weights_only=False)
    source = ckpt.get("recipe", {}).get("source")  # checkpoints from before recipes have none
    return {"iteration": ckpt["iteration"], "env_steps": ckpt["env_steps"],
            "train_hours": round(ckpt["train_seconds"] / 3600, 3), "onnx_max_abs_diff": diff,
            **({"recipe": source} if source else {})}


def ship_checkpoint(task: str, checkpoint: Path, models_dir: Path = MODELS_DIR) -> dict:
    """Export a checkpoint as `task`'s policy in `models_dir` and register it there."""
    from worker.policy import register_policy

    path = models_dir / f"{task}.onnx"
    return register_policy(task, path, export_checkpoint(checkpoint, path))
