"""Per-kind hindsight ceiling beside the RL policies' held-out success: the Stage 2 table.

Joins ``pass_ceiling.py`` results (``CEILING_DIR/{SET}_{KIND}.json``) with ``evaluate`` runs of
each training seed's policy on the same minis and seeds (``EVAL_DIR/{SET}/{KIND}_s{SEED}/``)
and prints a markdown table: per kind and set, the starts, the ceiling, each seed's success,
their mean ± std and the mean's ratio to the ceiling; ``--json`` writes the same numbers.

    python benchmarks/kind_table.py CEILING_DIR EVAL_DIR [--kinds K ...] [--seeds 0 1 2]
        [--il-eval IL_DIR]

``--il-eval IL_DIR`` (the IL agent's ``evaluate`` runs of the same minis and seeds,
``IL_DIR/{SET}/{KIND}/``) adds the rules table: red lights and vehicle / pedestrian collisions
per km while each policy drives (``by_policy``), beside IL's on the same starts. A policy that
passes its actor and then runs the next red light has traded one failure for another.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

KINDS = ("stuck_vehicle", "static_obstacle", "red_light_runner", "jaywalker")


def table(ceiling_dir: Path, eval_dir: Path, kinds: list[str], seeds: list[int]) -> list[dict]:
    """One row per (kind, set) that has a ceiling or an evaluation."""
    rows = []
    for kind in kinds:
        for set_name in ("short", "long"):
            ceiling = ceiling_dir / f"{set_name}_{kind}.json"
            found = json.loads(ceiling.read_text()) if ceiling.is_file() else None
            rates: dict[int, float] = {}
            episodes = 0
            for seed in seeds:
                summary = eval_dir / set_name / f"{kind}_s{seed}" / "summary.json"
                if summary.is_file():
                    mini = json.loads(summary.read_text())["mini_success"]
                    rates[seed] = float(mini["rate"])
                    episodes = int(mini["episodes"])
            if found is None and not rates:
                continue
            mean = float(np.mean(list(rates.values()))) if rates else None
            cap = found["passable_share"] if found else None
            rows.append(
                {
                    "kind": kind,
                    "set": set_name,
                    "minis": len(found["per_scenario"]) if found else None,
                    "starts": found["starts"] if found else episodes,
                    "ceiling": cap,
                    "rl_per_seed": rates,
                    "rl_mean": mean,
                    "rl_std": float(np.std(list(rates.values()))) if len(rates) > 1 else None,
                    "ratio": mean / cap if mean is not None and cap else None,
                }
            )
    return rows


def _pct(x: float | None) -> str:
    return "—" if x is None else f"{100 * x:.1f}"


def markdown(rows: list[dict], seeds: list[int]) -> str:
    head = "| kind | set | minis × seeds | hindsight ceiling % | "
    head += " | ".join(f"RL seed {s} %" for s in seeds) + " | RL mean ± std % | RL / ceiling |"
    lines = [head, "|---|---|---|---|" + "---|" * len(seeds) + "---|---|"]
    for r in rows:
        per = [_pct(r["rl_per_seed"].get(s)) for s in seeds]
        spread = f" ± {100 * r['rl_std']:.1f}" if r["rl_std"] is not None else ""
        mean = _pct(r["rl_mean"]) + (spread if r["rl_mean"] is not None else "")
        ratio = "—" if r["ratio"] is None else f"{r['ratio']:.2f}"
        minis = f"{r['minis']} × {r['starts'] // r['minis']}" if r["minis"] else str(r["starts"])
        lines.append(
            f"| {r['kind']} | {r['set']} | {minis} | {_pct(r['ceiling'])} | "
            + " | ".join(per)
            + f" | {mean} | {ratio} |"
        )
    return "\n".join(lines)


RULE_TYPES = ("red_light", "collision_vehicle", "collision_pedestrian")
"""The infractions of the rules table, per km."""


def _per_km(summary_path: Path, who: str) -> dict[str, float] | None:
    """Infractions per km of RULE_TYPES while ``who`` (``il`` or ``rl:``) drove."""
    if not summary_path.is_file():
        return None
    parts = json.loads(summary_path.read_text()).get("by_policy") or {}
    part = next((v for k, v in parts.items() if k == who or k.startswith(who)), None)
    if part is None:
        return None
    return {t: float(part["per_km"].get(t, 0.0)) for t in RULE_TYPES} | {"km": part["km"]}


def rules_table(eval_dir: Path, il_dir: Path, kinds: list[str], seeds: list[int]) -> str:
    """Markdown: per kind and set, the policies' infractions per km (mean over seeds) and IL's."""
    head = "| kind | set | driver | km | " + " | ".join(f"{t} / km" for t in RULE_TYPES) + " |"
    lines = [head, "|---|---|---|---|" + "---|" * len(RULE_TYPES)]
    for kind in kinds:
        for set_name in ("short", "long"):
            seeds_found = [
                r
                for s in seeds
                if (r := _per_km(eval_dir / set_name / f"{kind}_s{s}" / "summary.json", "rl:"))
            ]
            il = _per_km(il_dir / set_name / kind / "summary.json", "il")
            for label, found in (
                (f"RL, {len(seeds_found)} seeds (mean)", seeds_found),
                ("IL", [il] if il else []),
            ):
                if not found:
                    continue
                mean = {k: float(np.mean([f[k] for f in found])) for k in found[0]}
                cells = " | ".join(f"{mean[t]:.2f}" for t in RULE_TYPES)
                lines.append(f"| {kind} | {set_name} | {label} | {mean['km']:.2f} | {cells} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ceilings", type=Path)
    parser.add_argument("evals", type=Path)
    parser.add_argument("--kinds", nargs="+", default=list(KINDS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--il-eval", type=Path, default=None)
    args = parser.parse_args()
    rows = table(args.ceilings, args.evals, args.kinds, args.seeds)
    print(markdown(rows, args.seeds))
    if args.il_eval:
        print()
        print(rules_table(args.evals, args.il_eval, args.kinds, args.seeds))
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2) + "\n")


if __name__ == "__main__":
    main()
