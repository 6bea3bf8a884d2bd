"""Fail if a tracked file outside models/ and docs/figures/ is binary.

The repository holds the project only: trained models with their cards under models/, the
figures the docs show under docs/figures/. A wheel, a log or a plot anywhere else is something
a run left behind (benchmarks write their figures to docs/figures/, their data as JSON).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ALLOWED = ("models/", "docs/figures/")
SNIFF_BYTES = 8192
"""A file is binary when its first 8 kB hold a NUL byte (git's own test)."""


def binaries(root: Path) -> list[str]:
    """Tracked files outside :data:`ALLOWED` whose first bytes hold a NUL."""
    names = subprocess.run(
        ["git", "ls-files", "-z"], cwd=root, capture_output=True, check=True
    ).stdout.split(b"\0")
    found = []
    for raw in names:
        name = raw.decode()
        if not name or name.startswith(ALLOWED):
            continue
        path = root / name
        if path.is_file() and b"\0" in path.read_bytes()[:SNIFF_BYTES]:
            found.append(name)
    return found


if __name__ == "__main__":
    bad = binaries(Path(__file__).resolve().parents[1])
    for name in bad:
        print(f"error: binary file outside {' and '.join(ALLOWED)}: {name}", file=sys.stderr)
    sys.exit(1 if bad else 0)
