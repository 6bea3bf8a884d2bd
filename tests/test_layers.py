"""The package layout is layered: no module imports a package above its own.

Why a test: the layering is what lets a reader open one package knowing what it may depend on
(each package's ``__init__`` docstring says it); an import that runs back up a layer — even one
inside a function — would quietly turn the packages into one tangle again.
"""

from __future__ import annotations

import ast
from pathlib import Path

import defix_sumo

PACKAGE_ROOT = Path(defix_sumo.__file__).parent

LAYER = {
    "runtime": 1,
    "envs": 2,
    "stage1": 3,
    "stage2": 3,
    "replay": 3,
    "cli": 4,
    "__main__": 5,
}
"""Top-level package → its layer; every other package (``sim``, ``agents``, ...) is layer 0."""


def _package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def _imports(path: Path) -> list[tuple[int, str]]:
    found = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append((node.lineno, node.module))
        elif isinstance(node, ast.Import):
            found.extend((node.lineno, alias.name) for alias in node.names)
    return [(line, m) for line, m in found if m == "defix_sumo" or m.startswith("defix_sumo.")]


def _violations() -> list[str]:
    bad = []
    for path in sorted(PACKAGE_ROOT.rglob("*.py")):
        rel = path.relative_to(PACKAGE_ROOT)
        own = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        own_layer = LAYER.get(own, 0)
        for line, module in _imports(path):
            target = _package_of(module)
            if not target or target == own:
                continue
            target_layer = LAYER.get(target, 0)
            # a package may import only strictly lower layers; siblings stay apart
            if target_layer >= own_layer and (own_layer > 0 or target_layer > 0):
                bad.append(f"{rel}:{line} imports {module} (layer {target_layer} >= {own_layer})")
    return bad


def test_no_module_imports_its_own_layer_or_one_above() -> None:
    assert _violations() == []


def test_the_old_pipeline_package_is_gone() -> None:
    assert not (PACKAGE_ROOT / "pipeline").exists()


def test_every_layered_package_says_what_it_owns_and_may_import() -> None:
    for name in ("runtime", "stage1", "stage2", "replay"):
        doc = ast.get_docstring(ast.parse((PACKAGE_ROOT / name / "__init__.py").read_text()))
        assert doc and "Owns:" in doc and "May import:" in doc, name
