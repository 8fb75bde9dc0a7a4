"""The planner's own failure: the scene is valid, but no walk can be planned."""
from __future__ import annotations

from typing import Literal

PlanningErrorKind = Literal["blocked_start", "blocked_goal", "no_path"]
KINDS: tuple[str, ...] = ("blocked_start", "blocked_goal", "no_path")


class PlanningError(Exception):
    """`kind` is one of "blocked_start" (the character stands inside an obstacle's
    inflated footprint and no free cell is near), "blocked_goal" (the goal, or every
    standing spot in front of a seat, is blocked or unreachable) or "no_path"."""

    def __init__(self, kind: PlanningErrorKind, msg: str):
        if kind not in KINDS:
            raise ValueError(f"unknown planning error kind {kind!r}")
        super().__init__(msg)
        self.kind = kind
        self.msg = msg

    def as_dict(self) -> dict:
        return {"kind": self.kind, "msg": self.msg}

    def __str__(self) -> str:
        return f"{self.kind}: {self.msg}"

    def __reduce__(self):  # picklable across processes
        return (type(self), (self.kind, self.msg))
