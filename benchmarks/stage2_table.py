"""Tables of ``benchmarks/stage2_targets.sh``'s results: held-out mini-scenario success per agent
and failure kind, training cost per policy, and the RL agent alone on whole routes.

    python benchmarks/stage2_table.py OUT
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def _load(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def main(out: Path) -> None:
    print("| failure kind | agent | held-out short | held-out long | training frames / wall |")
    print("|---|---|---|---|---|")
    for kind_dir in sorted((out / "heldout").glob("*")):
        rates: dict[str, list[float]] = {"short": [], "long": []}
        for agent_dir in sorted(kind_dir.glob("*")):
            cells = []
            for split in ("short", "long"):
                s = _load(agent_dir / split / "summary.json")
                m = (s or {}).get("mini_success")
                cells.append(
                    f"{100 * m['rate']:.1f} % ({m['successes']}/{m['episodes']}, "
                    f"{len(m['per_scenario'])} minis)"
                    if m
                    else "—"
                )
            cost = ""
            if agent_dir.name.startswith("rl_s"):
                metrics = _load(
                    out / "lib" / f"{kind_dir.name}_{agent_dir.name[3:]}" / "metrics.json"
                )
                if metrics:
                    cost = f"{metrics['frames']} / {metrics['wall_s']:.0f} s"
            print(f"| {kind_dir.name} | {agent_dir.name} | {cells[0]} | {cells[1]} | {cost} |")
            if agent_dir.name.startswith("rl_s"):
                for split in ("short", "long"):
                    m = (_load(agent_dir / split / "summary.json") or {}).get("mini_success")
                    if m:
                        rates[split].append(100 * m["rate"])
        if len(rates["short"]) > 1:
            import numpy as np

            cells = [
                f"**{np.mean(rates[k]):.1f} ± {np.std(rates[k]):.1f} %** ({len(rates[k])} seeds)"
                for k in ("short", "long")
            ]
            print(f"| {kind_dir.name} | RL, mean over seeds | {cells[0]} | {cells[1]} | |")
    alone = _load(out / "rl_alone" / "short" / "summary.json")
    if alone:
        m, sd = alone["mean"], alone["std"]
        print(
            f"\nRL agent alone on short (seeds {alone['seeds']}, {len(alone['routes'])} runs): "
            f"RC {m['rc']:.2f} ± {sd['rc']:.2f}, IS {m['is']:.3f} ± {sd['is']:.3f}, "
            f"DS {m['ds']:.2f} ± {sd['ds']:.2f}"
        )


if __name__ == "__main__":
    main(Path(sys.argv[1]))
