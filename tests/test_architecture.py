"""The package layering of docs/architecture.md, checked on the source: the runtime
packages never import training/, and no project modules import each other in a
circle (imports inside functions count too: they are dependencies all the same)."""
from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("simulation", "services", "api", "planner", "worker", "training", "interscene")
RUNTIME = ("simulation", "services", "api", "planner", "worker")
# The simulation core sits at the bottom: of ours it may use only these leaf contracts.
SIMULATION_MAY_IMPORT = {"services.errors", "services.config"}


def _modules() -> dict[str, Path]:
    mods = {}
    for pkg in PACKAGES:
        for path in (REPO / pkg).rglob("*.py"):
            parts = path.relative_to(REPO).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            mods[name] = path
    return mods


def import_graph() -> dict[str, set[str]]:
    """module -> the project modules it imports (the longest known prefix of each name)."""
    mods = _modules()

    def known(name: str) -> str | None:
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    graph: dict[str, set[str]] = defaultdict(set)
    for name, path in mods.items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                targets = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            else:
                continue
            for t in filter(None, map(known, targets)):
                if t != name:
                    graph[name].add(t)
        graph.setdefault(name, set())
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]; counter[0] += 1
        stack.append(root); on.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]; counter[0] += 1
                    stack.append(w); on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop(); on.discard(w); comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def test_the_runtime_packages_never_import_training():
    graph = import_graph()
    bad = {m: sorted(t for t in ts if t.split(".")[0] == "training")
           for m, ts in graph.items() if m.split(".")[0] in RUNTIME}
    bad = {m: ts for m, ts in bad.items() if ts}
    assert not bad, f"runtime modules importing training/: {bad}"


def test_the_simulation_core_imports_only_itself_and_two_leaf_contracts():
    graph = import_graph()
    bad = {m: sorted(t for t in ts if t.split(".")[0] != "simulation" and t not in SIMULATION_MAY_IMPORT)
           for m, ts in graph.items() if m.split(".")[0] == "simulation"}
    bad = {m: ts for m, ts in bad.items() if ts}
    assert not bad, f"simulation/ modules importing higher layers: {bad}"
    for leaf in SIMULATION_MAY_IMPORT:  # leaves: they import nothing of ours
        assert not graph[leaf], f"{leaf} imports {sorted(graph[leaf])}"


def test_nothing_but_the_analysis_scripts_and_tests_import_the_analysis_scripts():
    graph = import_graph()
    bad = {m: sorted(t for t in ts if t.startswith("training.analysis"))
           for m, ts in graph.items() if not m.startswith("training.analysis")}
    bad = {m: ts for m, ts in bad.items() if ts}
    assert not bad, f"library modules importing training/analysis/: {bad}"


def test_no_import_circles():
    found = cycles(import_graph())
    assert not found, f"modules importing each other in a circle: {found}"


def test_the_checks_see_a_circle_and_a_wrong_way_import():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []
    graph = import_graph()
    assert "simulation.humanoid" in graph["worker.scheduler"]  # the fall rule's one home
    assert "training.env" in graph["training.train"]
