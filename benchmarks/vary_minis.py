"""Write training variations of mined minis into a folder: other timings, sites or queues.

    python benchmarks/vary_minis.py MINI_DIR OUT_DIR [--per-mini 8] [--seed 0]
    python benchmarks/vary_minis.py MINI_DIR OUT_DIR --sites 12 [--site-routes train-fit]
    python benchmarks/vary_minis.py MINI_DIR OUT_DIR --queues 2

``--per-mini``: timing and start variations at the mined site (``stage2/mini_variations.py``);
``--sites``: the failure at that many other sites of the training routes, drawn by the kind's
site finder away from every evaluation and validation placement (``stage2/site_minis.py``);
``--queues``: that many minis a mined stuck car or box with 1-3 cars queued behind it, the ego
at the back of the queue (``stage2/queue_minis.py``).
OUT_DIR then holds the minis and what was drawn from them: ``train-rl --scenarios OUT_DIR``.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def main() -> None:
    from defix_sumo.resources import resolve_network, resolve_routes
    from defix_sumo.sim.network import NetworkMap

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("minis", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--per-mini", type=int, default=8, help="timing variations per mini")
    p.add_argument("--sites", type=int, default=0, help="other sites per mini (instead)")
    p.add_argument("--queues", type=int, default=0, help="queue minis per mini (instead)")
    p.add_argument("--site-routes", default="train-fit", help="routes the sites are drawn on")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--net", default=None)
    args = p.parse_args()
    sources = sorted(args.minis.glob("*.rou.xml"))
    net_file = resolve_network(args.net)
    network = NetworkMap(net_file)
    if args.queues:
        from defix_sumo.stage2.queue_minis import queue_minis

        written = queue_minis(sources, args.out, args.queues, args.seed, network)
        what = "queue minis"
    elif args.sites:
        from defix_sumo.sim.kind_sites import load_town
        from defix_sumo.stage2.site_minis import site_minis

        routes = resolve_routes(args.site_routes)[1]
        written = site_minis(
            sources, routes, args.out, args.sites, args.seed, network, load_town(net_file)
        )
        what = f"site minis on {args.site_routes}"
    else:
        from defix_sumo.stage2.mini_variations import vary_minis

        written = vary_minis(sources, args.out, args.per_mini, args.seed, network)
        what = "variations"
    print(f"{len(sources)} minis + {len(written) - len(sources)} {what} in {args.out}")


if __name__ == "__main__":
    main()
