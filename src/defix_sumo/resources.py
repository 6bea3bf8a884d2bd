"""Where the bundled town and route sets live, and how names on the command line resolve.

The bundled ``networks/`` and ``routes/`` sit at the repository root (the design card's layout).
They are found from ``$DEFIX_SUMO_ROOT``, the current directory, or the source checkout this
package was installed from, in that order.
"""

from __future__ import annotations

import os
from pathlib import Path

from defix_sumo.errors import UserError

DEFAULT_NETWORK = "town05"
ROUTE_SETS = ("train", "short", "long", "mini", "val", "train-fit")

VALIDATION_EVERY_N = 6
"""Every 6th route of ``train`` (``train_05``, ``train_11``, ..., ``train_47``: 8 of 48) is a
*validation* route: the set ``val``. ``train-fit`` is the other 40.

Why a fixed split: choices (the DAgger round to ship, a threshold, a checkpoint) must be made on
routes the model never learned from and that are never reported; ``short`` and ``long`` are only
ever scored. Stage 1 collects its data on ``train-fit`` and ranks its rounds on ``val``."""

_SPLITS = {"val": True, "train-fit": False}
"""Derived set → whether it holds the validation routes of ``train``."""


class ResourceError(UserError, FileNotFoundError):
    """A named network or route set cannot be found."""


def project_root() -> Path:
    """The directory holding ``networks/`` and ``routes/``."""
    candidates = []
    if os.environ.get("DEFIX_SUMO_ROOT"):
        candidates.append(Path(os.environ["DEFIX_SUMO_ROOT"]))
    candidates.append(Path.cwd())
    candidates.append(Path(__file__).resolve().parents[2])
    for root in candidates:
        if (root / "networks" / f"{DEFAULT_NETWORK}.net.xml").is_file():
            return root
    raise ResourceError(
        "cannot find the bundled networks/ and routes/: run from the repository root or set "
        "DEFIX_SUMO_ROOT (looked in: " + ", ".join(str(c) for c in candidates) + ")"
    )


def resolve_network(name_or_path: str | None) -> Path:
    """A network file from a path or a bundled name (default: the bundled town)."""
    if name_or_path:
        path = Path(name_or_path)
        if path.is_file():
            return path
        if (
            path.suffix == ""
            and (project_root() / "networks" / f"{name_or_path}.net.xml").is_file()
        ):
            return project_root() / "networks" / f"{name_or_path}.net.xml"
        raise ResourceError(f"{name_or_path}: network file not found")
    return project_root() / "networks" / f"{DEFAULT_NETWORK}.net.xml"


def resolve_routes(name_or_path: str) -> tuple[str, list[Path]]:
    """(route-set name, scenario files) from a bundled set name, a directory or one file."""
    path = Path(name_or_path)
    if name_or_path in _SPLITS and not path.exists():
        _, train = resolve_routes("train")
        want = _SPLITS[name_or_path]
        picked = [f for i, f in enumerate(train) if (i % VALIDATION_EVERY_N == 5) == want]
        return name_or_path, picked
    if name_or_path in ROUTE_SETS and not path.exists():
        path = project_root() / "routes" / name_or_path
    if path.is_dir():
        files = sorted(path.glob("*.rou.xml"))
        if not files:
            raise ResourceError(f"{path}: no *.rou.xml scenario files in this directory")
        return path.name, files
    if path.is_file():
        return path.name.split(".")[0], [path]
    raise ResourceError(
        f"{name_or_path}: not a route set ({', '.join(ROUTE_SETS)}), directory or .rou.xml file"
    )
