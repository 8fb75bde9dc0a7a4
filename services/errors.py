"""Exceptions shared across components.

`InputError` is the one way any component (schemas, geometry, planner, pipeline)
says "the user's input is wrong"; the API turns it into a 422 with
`{"detail": [{"loc": [...], "msg": ...}]}` and the worker fails the job (no retry)
with a message naming the field.
"""
from __future__ import annotations


class InputError(Exception):
    """Bad user input found by any component; `loc` is a path like
    ["scene", "objects", 0, "mesh"] and `msg` a readable reason."""

    def __init__(self, loc: list, msg: str):
        super().__init__(msg)
        self.loc = list(loc)
        self.msg = msg

    def as_dict(self) -> dict:
        return {"loc": list(self.loc), "msg": self.msg, "type": "input_error"}

    def __str__(self) -> str:
        where = ".".join(str(p) for p in self.loc)
        return f"{where}: {self.msg}" if where else self.msg

    def __reduce__(self):  # picklable across processes
        return (type(self), (self.loc, self.msg))


class JobCanceled(Exception):
    """Raised by the pipeline when its `should_cancel()` callable returned True."""


class JobTimeout(Exception):
    """Raised inside the worker when a job ran past its wall-clock limit."""
