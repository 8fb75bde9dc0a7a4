"""Path planning for the walking character: occupancy grid, A*, smoothing and a
timed trajectory; as a library (`planner.plan`, `ScenePlanner`), an HTTP service
(`planner.service`) and a client that uses either (`planner.client.plan`).
Submodules are imported lazily so `import planner` stays cheap."""
from planner.errors import PlanningError

__all__ = ["PlanningError"]
