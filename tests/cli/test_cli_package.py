"""The CLI package layout: verb modules depend only on ``common``, and the registry is complete."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import defix_sumo.cli as cli_pkg
from defix_sumo.cli import VERBS, main

CLI_DIR = Path(cli_pkg.__file__).resolve().parent
VERB_MODULES = sorted(p.stem for p in CLI_DIR.glob("*.py") if p.stem not in ("__init__", "common"))


def _cli_imports(path: Path) -> set[str]:
    """Submodules of ``defix_sumo.cli`` that ``path`` imports, at top level or inside functions."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module is not None:
            if node.level:
                raise AssertionError(f"{path.name}: use absolute imports")
            if node.module == "defix_sumo.cli":
                found.update(a.name for a in node.names)
            elif node.module.startswith("defix_sumo.cli."):
                found.add(node.module.split(".")[2])
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("defix_sumo.cli."):
                    found.add(a.name.split(".")[2])
    return found


@pytest.mark.parametrize("name", VERB_MODULES)
def test_verb_modules_import_only_common(name: str) -> None:
    assert _cli_imports(CLI_DIR / f"{name}.py") <= {"common"}


def test_common_imports_no_verb_module() -> None:
    assert _cli_imports(CLI_DIR / "common.py") == set()


def test_registry_lists_every_verb_in_help_order(capsys: pytest.CaptureFixture[str]) -> None:
    assert list(VERBS) == [
        "evaluate",
        "build-town",
        "make-routes",
        "validate",
        "town-map",
        "replay",
        "stage1",
        "collect",
        "train-il",
        "dagger",
        "ship-il",
        "mine",
        "train-rl",
        "train-classifier",
        "loop",
        "report",
        "ship",
        "fetch-models",
    ]
    assert {fn.__module__.rsplit(".", 1)[1] for fn in VERBS.values()} == set(VERB_MODULES)
    assert main([]) == 0
    out = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in out[3:]] == list(VERBS)


def test_unknown_verb_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["no-such-verb"]) == 2
    assert "expected one of evaluate, build-town" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("text", "seeds"),
    [("0,1,2", (0, 1, 2)), ("0..4", (0, 1, 2, 3, 4)), ("0..2,10", (0, 1, 2, 10)), ("7", (7,))],
)
def test_seeds_take_lists_and_inclusive_ranges(text: str, seeds: tuple[int, ...]) -> None:
    from defix_sumo.cli.common import _seeds

    assert _seeds(text) == seeds


@pytest.mark.parametrize("text", ["0..", "a,b", "5..2", "0...3"])
def test_a_bad_seed_list_is_a_usage_error_naming_it(
    text: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["evaluate", "--out", "unused", "--seeds", text])
    assert exc.value.code == 2
    assert f"got {text!r}" in capsys.readouterr().err


def test_version_prints_the_package_version(capsys: pytest.CaptureFixture[str]) -> None:
    from defix_sumo import __version__

    for flag in ("--version", "-V"):
        assert main([flag]) == 0
        assert capsys.readouterr().out == f"defix_sumo {__version__}\n"
