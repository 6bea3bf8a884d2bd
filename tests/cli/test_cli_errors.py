"""Every verb's bad input ends in the one ``error:`` line docs/errors.md gives, with status 2.

The table in docs/errors.md is the specification: each row is run as written (``OUT`` replaced by
a path in a temporary folder), and the test checks the exit status, that stderr is exactly that
one line (no traceback, no usage block, no progress bar) and that ``OUT`` was not created.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOC = REPO / "docs" / "errors.md"
ROW = re.compile(
    r"^\| `python -m defix_sumo (?P<cmd>[^`]+)` \| (?P<rc>\d+) \| `` (?P<err>.+) `` \|$"
)


def _rows() -> list[tuple[str, int, str]]:
    rows = [m.groups() for line in DOC.read_text().splitlines() if (m := ROW.match(line))]
    return [(cmd, int(rc), err) for cmd, rc, err in rows]


def test_the_table_covers_every_verb() -> None:
    from defix_sumo.cli import VERBS

    verbs = {cmd.split()[0] for cmd, _, _ in _rows()}
    assert verbs == set(VERBS)


@pytest.mark.parametrize(("cmd", "rc", "err"), _rows(), ids=[r[0] for r in _rows()])
def test_a_bad_argument_gives_one_error_line_and_writes_nothing(
    cmd: str, rc: int, err: str, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    argv = [a.replace("OUT", str(out)) for a in shlex.split(cmd)]
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    done = subprocess.run(
        [sys.executable, "-m", "defix_sumo", *argv],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=300,
    )
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert (done.returncode, lines) == (rc, [err])
    assert not out.exists()
