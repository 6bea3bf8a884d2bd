"""Copy a folder of minis, giving each the red light just past its success line, if any.

``mine`` and the site minis now write that light into a mini (``stage2/mine.through_stop_line``);
minis mined before it have none. This copies a tree of them (``MINIS/SET/KIND/*.rou.xml``, as
``benchmarks/stage2_targets.sh`` reads it) so the same failures can be trained and evaluated
with and without the light:

    python benchmarks/stop_line_minis.py SRC_DIR DST_DIR

Prints every mini that gets a light, and the count per folder.
"""

from __future__ import annotations

import argparse
import shutil
from collections import Counter
from pathlib import Path


def main() -> None:
    import math

    from defix_sumo.resources import resolve_network
    from defix_sumo.sim.network import NetworkMap
    from defix_sumo.stage2.mini_stop_line import add_stop_line

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("src", type=Path, help="a folder of minis (searched recursively)")
    p.add_argument("dst", type=Path, help="where the copy goes (must not exist)")
    p.add_argument("--net", default=None)
    args = p.parse_args()
    if args.dst.exists():
        p.error(f"{args.dst}: exists; give a new folder")
    shutil.copytree(args.src, args.dst, symlinks=False)
    network = NetworkMap(resolve_network(args.net))
    files, lit = Counter[Path](), Counter[Path]()
    for path in sorted(args.dst.rglob("*.rou.xml")):
        spec = add_stop_line(path, network)
        files[path.parent] += 1
        if math.isfinite(spec.stop_line_progress_m):
            lit[path.parent] += 1
            ahead = spec.stop_line_progress_m - spec.pass_progress_m
            print(f"{path.relative_to(args.dst)}: stop line {ahead:.1f} m past the success line")
    for folder in sorted(files):
        print(f"{folder.relative_to(args.dst)}: {lit[folder]} of {files[folder]} minis")


if __name__ == "__main__":
    main()
