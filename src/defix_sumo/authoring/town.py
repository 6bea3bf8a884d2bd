"""Build the bundled Town05-like network from its plain sources with netconvert.

The sources in ``networks/town05/`` (nodes, edges, connections, types and a ``.netccfg``) are the
truth; ``networks/town05.net.xml`` is their committed build output, so that the simulator never
needs netconvert at run time. Rebuilding is deterministic apart from netconvert's header comment
(date, absolute paths), which :func:`strip_header` removes for comparisons.
"""

from __future__ import annotations

import argparse
import logging
import re
import shutil
import subprocess
from pathlib import Path

from defix_sumo.resources import ResourceError

logger = logging.getLogger(__name__)

REPO_ROOT = Path(__file__).resolve().parents[3]
DEFAULT_SOURCE_DIR = REPO_ROOT / "networks" / "town05"
DEFAULT_NET = REPO_ROOT / "networks" / "town05.net.xml"
CONFIG_NAME = "town05.netccfg"

_HEADER = re.compile(r"<!--.*?-->\s*", re.DOTALL)


def build_grid_network(out_net: Path, number: int = 3, length_m: float = 100.0) -> Path:
    """A small netgenerate grid with the town's conventions, for tests and benchmarks.

    2 lanes a direction of 3.5 m, guessed signals, sidewalks (lane 0), crosswalks and walking
    areas: the same lane layout as the town, at a fraction of its size.
    """
    netgenerate = shutil.which("netgenerate")
    if netgenerate is None:
        raise FileNotFoundError("netgenerate not found on PATH (pip install eclipse-sumo)")
    out_net = Path(out_net)
    cmd = [
        netgenerate, "--grid", "--grid.number", str(number), "--grid.length", str(length_m),
        "-L", "2", "--tls.guess", "--sidewalks.guess", "--crossings.guess", "--walkingareas",
        "--default.lanewidth", "3.5", "-o", str(out_net),
    ]  # fmt: skip
    subprocess.run(cmd, check=True, capture_output=True)
    return out_net


def strip_header(net_xml: str) -> str:
    """Drop XML comments (netconvert's header holds a date and absolute paths) for comparison."""
    return _HEADER.sub("", net_xml)


def build_town(source_dir: Path = DEFAULT_SOURCE_DIR, out_net: Path = DEFAULT_NET) -> Path:
    """Run netconvert on ``source_dir``'s config and write the network to ``out_net``.

    Args:
        source_dir: folder with ``town05.netccfg`` and the plain XML files it names.
        out_net: the ``.net.xml`` to write; its parent folder is created.

    Returns:
        ``out_net``.

    Raises:
        FileNotFoundError: netconvert is not installed or the config is missing.
        subprocess.CalledProcessError: netconvert rejected the sources.
    """
    config = Path(source_dir) / CONFIG_NAME
    if not config.is_file():
        raise ResourceError(
            f"{source_dir}: no netconvert config {CONFIG_NAME} (--source: a town source folder)"
        )
    netconvert = shutil.which("netconvert")
    if netconvert is None:
        raise FileNotFoundError("netconvert not found on PATH (pip install eclipse-sumo)")
    out_net = Path(out_net)
    out_net.parent.mkdir(parents=True, exist_ok=True)
    cmd = [netconvert, "-c", str(config), "-o", str(out_net)]
    logger.info("building %s: %s", out_net, " ".join(cmd))
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    return out_net


def main(argv: list[str] | None = None) -> None:
    """Command line: ``python -m defix_sumo.authoring.town [--src DIR] [--out NET]``."""
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--src", type=Path, default=DEFAULT_SOURCE_DIR, help="source folder")
    parser.add_argument("--out", type=Path, default=DEFAULT_NET, help="network file to write")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    build_town(args.src, args.out)


if __name__ == "__main__":
    main()
