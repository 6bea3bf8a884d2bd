"""Write training variations of mined minis (``stage2/mini_variations.py``) into a folder.

    python benchmarks/vary_minis.py MINI_DIR OUT_DIR [--per-mini 8] [--seed 0]

OUT_DIR then holds the minis and their variations: ``train-rl --scenarios OUT_DIR``.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def main() -> None:
    from defix_sumo.resources import resolve_network
    from defix_sumo.sim.network import NetworkMap
    from defix_sumo.stage2.mini_variations import vary_minis

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("minis", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--per-mini", type=int, default=8)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--net", default=None)
    args = p.parse_args()
    sources = sorted(args.minis.glob("*.rou.xml"))
    network = NetworkMap(resolve_network(args.net))
    written = vary_minis(sources, args.out, args.per_mini, args.seed, network)
    print(f"{len(sources)} minis + {len(written) - len(sources)} variations in {args.out}")


if __name__ == "__main__":
    main()
