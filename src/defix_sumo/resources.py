"""Where the bundled town and route sets live, and how names on the command line resolve.

The bundled ``networks/`` and ``routes/`` are package data (``defix_sumo/assets``, read with
``importlib.resources``), so an installed wheel finds them; the repository's top-level
``networks/`` and ``routes/`` are links to them (the design card's layout). A folder named by
``$DEFIX_SUMO_ROOT``, or the current directory, that has its own ``networks/town05.net.xml``
takes precedence: that is how a checkout with edited route sets is used. ``models/`` is not
package data (``fetch-models`` copies it); it is looked up in the same places.
"""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

from defix_sumo.errors import UserError

DEFAULT_NETWORK = "town05"
ROUTE_SETS = ("train", "short", "long", "mini", "val", "train-fit", "val-long")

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


def package_assets() -> Path:
    """The ``networks/`` and ``routes/`` shipped inside the package."""
    return Path(str(resources.files("defix_sumo").joinpath("assets")))


def configs_dir() -> Path:
    """The shipped YAML configs (``configs/*.yaml``, package data)."""
    return Path(str(resources.files("defix_sumo").joinpath("configs")))


def _roots() -> list[Path]:
    roots = []
    if os.environ.get("DEFIX_SUMO_ROOT"):
        roots.append(Path(os.environ["DEFIX_SUMO_ROOT"]))
    roots.append(Path.cwd())
    roots.append(Path(__file__).resolve().parents[2])  # the source checkout, when there is one
    return roots


def project_root() -> Path:
    """The folder whose ``networks/``, ``routes/`` and ``models/`` are used.

    ``$DEFIX_SUMO_ROOT``, the current directory or the source checkout, the first that holds a
    ``networks/town05.net.xml``; else the package's own assets (an installed wheel, run
    anywhere), which hold no ``models/``.
    """
    for root in _roots():
        if (root / "networks" / f"{DEFAULT_NETWORK}.net.xml").is_file():
            return root
    return package_assets()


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
