"""The package layout is layered: each package has its own place, and imports only below it.

Why a test: the layering is what lets a reader open one package knowing what it may depend on
(each package's ``__init__`` docstring says it under "May import:"); an import that runs back up
a layer, or one that closes a circle between two modules, even inside a function, would quietly
turn the packages into one tangle again.

Three rules, each checked on the source (every ``import``, wherever it stands):

1. every package and top-level module has a distinct place in :data:`ORDER`, and imports only
   what stands strictly below it;
2. a package imports only what its docstring's "May import:" names (so a "Never" holds even
   for a package below it), and nothing its "Never" names;
3. no two modules import each other, directly or through others.
"""

from __future__ import annotations

import ast
import re
from collections.abc import Iterable, Mapping
from pathlib import Path

import defix_sumo

PACKAGE_ROOT = Path(defix_sumo.__file__).parent
PREFIX = "defix_sumo."

ORDER = (
    "errors",
    "io_utils",
    "config",
    "resources",
    "provenance",
    "metrics",
    "sim",
    "sensors",
    "record",
    "data",
    "agents",
    "control",
    "authoring",
    "runtime",
    "envs",
    "stage1",
    "stage2",
    "replay",
    "cli",
    "__main__",
)
"""Every package and top-level module of ``defix_sumo``, lowest first."""

FOUNDATION = frozenset(("errors", "io_utils", "config", "resources", "provenance"))
"""What a docstring means by "the foundation modules"."""

Imports = Mapping[str, Iterable[tuple[int, str]]]
"""Module (``sim.world``) → (line, imported ``defix_sumo`` module) for each import in it."""


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE_ROOT).with_suffix("")
    parts = [p for p in rel.parts if p != "__init__"]
    return ".".join(parts)


def _source_imports() -> dict[str, list[tuple[int, str]]]:
    modules = {_module_name(p): p for p in sorted(PACKAGE_ROOT.rglob("*.py"))}
    found: dict[str, list[tuple[int, str]]] = {}
    for name, path in modules.items():
        edges = found.setdefault(name, [])
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                base = node.module
                for alias in node.names:  # ``from defix_sumo.sim import world`` is sim.world
                    sub = f"{base}.{alias.name}"
                    inner = sub.removeprefix(PREFIX)
                    edges.append((node.lineno, sub if inner in modules else base))
            elif isinstance(node, ast.Import):
                edges.extend((node.lineno, alias.name) for alias in node.names)
    return {
        name: [
            (line, m.removeprefix("defix_sumo."))
            for line, m in edges
            if m.startswith("defix_sumo.")
        ]
        for name, edges in found.items()
    }


def _top(module: str) -> str:
    return module.split(".")[0] if module else ""


def _declared(package: str) -> tuple[set[str], set[str]]:
    """The names a package's docstring gives under "May import:" and after "Never"."""
    doc = ast.get_docstring(ast.parse((PACKAGE_ROOT / package / "__init__.py").read_text()))
    assert doc and "Owns:" in doc and "May import:" in doc, f"{package}/__init__.py docstring"
    clause = doc.split("May import:", 1)[1].split("\n\n", 1)[0]
    allowed_text, _, never_text = clause.partition("Never")
    allowed = set(re.findall(r"``(\w+)``", allowed_text)) & set(ORDER)  # prose names others too
    if "foundation modules" in allowed_text:
        allowed |= FOUNDATION
    return allowed, set(re.findall(r"``(\w+)``", never_text)) & set(ORDER)


def order_violations(imports: Imports) -> list[str]:
    """Imports of a package at or above the importer's place in :data:`ORDER`."""
    bad = []
    for module, edges in imports.items():
        own = _top(module)
        for line, target in edges:
            other = _top(target)
            if other in ("", own):
                continue
            if ORDER.index(other) >= ORDER.index(own):
                bad.append(f"{module}:{line} imports {target} ({other} is not below {own})")
    return bad


def declared_violations(imports: Imports, declared: Mapping[str, tuple[set[str], set[str]]]):
    """Imports a package's docstring does not allow, or forbids by name."""
    bad = []
    for module, edges in imports.items():
        own = _top(module)
        if own not in declared:
            continue
        allowed, never = declared[own]
        for line, target in edges:
            other = _top(target)
            if other in ("", own):
                continue
            if other not in allowed or other in never:
                bad.append(f"{module}:{line} imports {target}: {own}'s docstring does not allow it")
    return bad


def import_circles(imports: Imports) -> list[list[str]]:
    """Strongly connected sets of two or more modules (Tarjan's algorithm)."""
    graph = {m: sorted({t for _, t in edges if t != m}) for m, edges in imports.items()}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    circles: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            part = []
            while True:
                w = stack.pop()
                part.append(w)
                if w == v:
                    break
            if len(part) > 1:
                circles.append(sorted(part))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return circles


def _packages() -> list[str]:
    return sorted(p.parent.name for p in PACKAGE_ROOT.glob("*/__init__.py"))


def test_every_package_and_module_has_its_own_place() -> None:
    tops = {_top(m) for m in _source_imports() if m}
    assert tops == set(ORDER)
    assert len(set(ORDER)) == len(ORDER)


def test_no_module_imports_its_own_layer_or_one_above() -> None:
    assert order_violations(_source_imports()) == []


def test_every_package_imports_only_what_its_docstring_allows() -> None:
    declared = {p: _declared(p) for p in _packages()}
    for package, (allowed, never) in declared.items():
        above = [a for a in allowed if ORDER.index(a) >= ORDER.index(package)]
        assert above == [], f"{package} may import {above}, which are not below it"
        assert never or package == ORDER[-2], f"{package}'s docstring names nothing under Never"
    assert declared_violations(_source_imports(), declared) == []


def test_no_two_modules_import_each_other() -> None:
    assert import_circles(_source_imports()) == []


def test_the_checks_catch_the_shapes_they_guard_against() -> None:
    """Each rule fails on the kind of import it exists for (a metrics → sim arrow while sim
    imports metrics; a circle inside one package; a "Never" import below the importer)."""
    upward = {
        "sim.infractions": [(1, "metrics.leaderboard")],
        "metrics.leaderboard": [(2, "sim.state")],
    }
    assert order_violations(upward) == [
        "metrics.leaderboard:2 imports sim.state (sim is not below metrics)"
    ]
    circle = {
        "sim.scenario_file": [(1, "sim.mini_scenario")],
        "sim.mini_scenario": [(1, "sim.scenario_file")],
    }
    assert import_circles(circle) == [["sim.mini_scenario", "sim.scenario_file"]]
    replay_runtime = {"replay.load": [(3, "runtime.episode")]}
    assert order_violations(replay_runtime) == []  # runtime is below replay ...
    declared = {"replay": ({"record", "sim"}, {"runtime"})}
    assert declared_violations(replay_runtime, declared)  # ... but replay says never
