"""The lock files agree with pyproject.toml and with what is installed.

`make lock` writes requirements-dev.lock (everything: runtime, training, tests, the
build backend) and requirements.lock (the runtime image's subset, constrained to the
same pins). These tests fail when someone edits pyproject.toml without re-locking,
when the two locks drift apart, or when the environment running the tests is not the
locked one.
"""
from __future__ import annotations

import re
import tomllib
from importlib import metadata
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

REPO = Path(__file__).resolve().parents[1]
PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s\\;]+)")


def read_lock(path: Path) -> dict[str, Version]:
    """name -> pinned version; every pin must carry at least one hash."""
    pins: dict[str, Version] = {}
    name = None
    hashed: dict[str, bool] = {}
    for line in path.read_text().splitlines():
        m = PIN.match(line)
        if m:
            name = canonicalize_name(m.group(1))
            assert name not in pins, f"{path.name}: {name} pinned twice"
            pins[name] = Version(m.group(2))
            hashed[name] = "--hash=sha256:" in line
        elif name and "--hash=sha256:" in line:
            hashed[name] = True
        elif line.strip() and not line.lstrip().startswith("#") and not line.startswith(" "):
            raise AssertionError(f"{path.name}: not an exact pin: {line!r}")
    unhashed = sorted(n for n, ok in hashed.items() if not ok)
    assert not unhashed, f"{path.name}: pins without a hash: {unhashed}"
    return pins


def project_requirements(extras: tuple[str, ...]) -> list[Requirement]:
    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    optional = project.get("optional-dependencies", {})
    reqs, todo, seen = [Requirement(r) for r in project["dependencies"]], list(extras), set()
    while todo:
        extra = todo.pop()
        if extra in seen:
            continue
        seen.add(extra)
        for r in map(Requirement, optional[extra]):
            if canonicalize_name(r.name) == canonicalize_name(project["name"]):
                todo.extend(r.extras)  # interscene[train] inside dev
            else:
                reqs.append(r)
    return reqs


def _check_covers(lock: dict[str, Version], reqs: list[Requirement], lock_name: str) -> None:
    problems = []
    for r in reqs:
        if r.marker is not None and not r.marker.evaluate():
            continue
        name = canonicalize_name(r.name)
        if name not in lock:
            problems.append(f"{r.name} is in pyproject.toml but not in {lock_name}")
        elif not r.specifier.contains(lock[name], prereleases=True):
            problems.append(f"{r.name}: pyproject.toml asks {r.specifier}, {lock_name} pins {lock[name]}")
    assert not problems, "; ".join(problems) + ": run `make lock`"


def test_the_dev_lock_covers_every_declared_dependency():
    _check_covers(read_lock(REPO / "requirements-dev.lock"),
                  project_requirements(("dev", "train", "build")), "requirements-dev.lock")


def test_the_runtime_lock_covers_the_runtime_dependencies_and_leaves_out_training():
    runtime = read_lock(REPO / "requirements.lock")
    _check_covers(runtime, project_requirements(("build",)), "requirements.lock")
    assert "torch" not in runtime and "pytest" not in runtime


def test_the_runtime_lock_is_the_dev_lock_s_pins():
    dev, runtime = read_lock(REPO / "requirements-dev.lock"), read_lock(REPO / "requirements.lock")
    differ = {n: (str(v), str(dev.get(n))) for n, v in runtime.items() if dev.get(n) != v}
    assert not differ, f"requirements.lock and requirements-dev.lock disagree: {differ}"


def test_the_installed_packages_are_the_locked_versions():
    stale = {}
    for name, version in read_lock(REPO / "requirements-dev.lock").items():
        try:
            installed = Version(metadata.version(name))
        except metadata.PackageNotFoundError:
            stale[name] = (str(version), None)
            continue
        if installed != version:
            stale[name] = (str(version), str(installed))
    assert not stale, f"installed packages differ from the lock (locked, installed): {stale}; run `make install`"


def test_a_drifted_pyproject_is_caught():
    """The check itself: a floor above the pin, or a package missing from the lock."""
    lock = {"numpy": Version("2.4.6")}
    with pytest.raises(AssertionError, match="numpy"):
        _check_covers(lock, [Requirement("numpy>=3")], "x.lock")
    with pytest.raises(AssertionError, match="scipy"):
        _check_covers(lock, [Requirement("scipy")], "x.lock")
    _check_covers(lock, [Requirement("numpy>=2,<3")], "x.lock")
