"""A stand-in follow policy for smoke tests, benchmarks and CI before a trained one
exists: a real ONNX graph (run by onnxruntime like any policy) whose action always
holds the standing pose, with a manifest entry that passes worker.policy's checks.

    python -m worker.stub_policy DIR     # writes DIR/follow.onnx and DIR/manifest.json

With it, `idle` jobs succeed (the character stands still); walks end with a step
timeout (failed, with a partial clip). Needs the `onnx` package (the dev extras).
Never point a production server at it.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from simulation import observations as O
from worker.policy import register_policy

NOTE = "stub: holds the standing pose (worker.stub_policy); for tests and benchmarks only"


def hold_action() -> np.ndarray:
    """The action in [-1, 1] whose PD targets are the standing pose's joint angles."""
    q = H.standing_qpos(0.0, 0.0, 0.0)[7:H.QPOS_SIZE]
    return np.clip(H.target_to_action(q), -1.0, 1.0).astype(np.float32)


def write_hold_policy(models_dir: str | Path) -> Path:
    """Write follow.onnx (actions = obs @ 0 + hold_action) and manifest.json into
    `models_dir`; returns the folder."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    d = Path(models_dir)
    d.mkdir(parents=True, exist_ok=True)
    obs_dim = O.CHARACTER_STATE_DIM + O.FOLLOW_GOAL_DIM
    weights = np.zeros((obs_dim, H.NUM_DOF), np.float32)
    graph = helper.make_graph(
        [helper.make_node("MatMul", ["obs", "W"], ["zero"]), helper.make_node("Add", ["zero", "b"], ["actions"])],
        "hold_pose",
        [helper.make_tensor_value_info("obs", TensorProto.FLOAT, ["n", obs_dim])],
        [helper.make_tensor_value_info("actions", TensorProto.FLOAT, ["n", H.NUM_DOF])],
        [numpy_helper.from_array(weights, "W"), numpy_helper.from_array(hold_action()[None], "b")])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    path = d / "follow.onnx"
    path.write_bytes(model.SerializeToString())
    (d / "manifest.json").unlink(missing_ok=True)
    register_policy("follow", path, {"iteration": 0, "note": NOTE})
    return d


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m worker.stub_policy DIR")
    print(write_hold_policy(sys.argv[1]))
