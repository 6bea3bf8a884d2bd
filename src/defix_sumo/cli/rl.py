"""CLI verb ``train-rl``: a TorchRL DQN on mini-scenario(s), added to a policy library."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from defix_sumo.cli.common import VerbParser


def cmd_train_rl(argv: list[str]) -> int:
    """Train one DQN policy on mini-scenarios and add it to the policy library."""
    p = VerbParser(prog="defix_sumo train-rl", description=cmd_train_rl.__doc__)
    p.add_argument(
        "--routes",
        "--scenarios",
        dest="scenarios",
        required=True,
        help="a mini-scenario file or a directory of them (--scenarios: the older name)",
    )
    p.add_argument(
        "--out", required=True, type=Path, help="LIB_DIR/NAME: the policy's folder in a library"
    )
    p.add_argument(
        "--config",
        default=None,
        help="YAML of the keys to change in configs/rl.yaml (default: configs/rl.yaml as shipped)",
    )
    p.add_argument("--frames", type=int, default=None, help="decisions to collect")
    p.add_argument("--workers", type=int, default=None, help="collector processes")
    p.add_argument("--seed", type=int, default=None, help="the run's seed (default: the config's)")
    p.add_argument("--net", default=None, help="the minis' SUMO network (default: the town)")
    p.add_argument(
        "--checkpoint",
        "--il-checkpoint",
        dest="il_checkpoint",
        default=None,
        help="IL net whose frozen features are the state (default: models/il/best.pt; "
        "--il-checkpoint: the older name)",
    )
    args = p.parse_args(argv)
    from dataclasses import replace

    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary
    from defix_sumo.resources import project_root, resolve_routes
    from defix_sumo.sim.mini_scenario import mini_spec
    from defix_sumo.sim.scenario_file import load_scenario
    from defix_sumo.stage2.train_rl import TrainRLConfig, train_rl

    cfg = TrainRLConfig.load(args.config)
    overrides = {k: getattr(args, k) for k in ("frames", "workers", "seed")}
    cfg = replace(cfg, **{k: v for k, v in overrides.items() if v is not None})
    if args.net is not None:
        from defix_sumo.resources import resolve_network

        cfg = replace(cfg, net_file=str(resolve_network(args.net)))
    _, files = resolve_routes(args.scenarios)
    specs = [mini_spec(load_scenario(f)) for f in files]
    plain = [str(f) for f, s in zip(files, specs, strict=True) if s is None]
    if plain:
        from defix_sumo.resources import ResourceError

        raise ResourceError(f"not mini-scenarios (no defix.mini.* params): {', '.join(plain[:3])}")
    il = Path(args.il_checkpoint or project_root() / "models" / "il" / "best.pt")
    failure = Counter(s.failure for s in specs if s).most_common(1)[0][0]
    scenario_kind = Counter(s.scenario_kind for s in specs if s).most_common(1)[0][0]
    out: Path = args.out
    summary = train_rl(
        files,
        il,
        out,
        cfg,
        meta={"failure_kind": failure, "scenario_kind": scenario_kind},
    )
    library = PolicyLibrary(out.parent)
    library.add(PolicyEntry.from_training(out.name, failure, scenario_kind, list(files), summary))
    print(
        f"{out.name}: {summary.get('frames')} frames in {summary.get('wall_s', 0):.0f} s, "
        f"best greedy success {summary.get('best_eval_success_rate', 0):.2f} on held-out seeds; "
        f"added to {library.manifest_path}"
    )
    return 0
