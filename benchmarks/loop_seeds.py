"""Table II over several runs of one loop config: the spread a user should expect.

One run of the loop is one draw of everything it trains (the RL policy, the classifier): its
Table II is one seed's digits. Given runs of the same config that differ only in their training
seeds (or in the host's kernels), this prints each row's mean ± std over the runs and, per run,
the last kept DeFIX agent against IL paired over route × seed (ΔRC and ΔDS ± SE), and the
validation verdicts.

``python benchmarks/loop_seeds.py RUN [RUN ...] [--out benchmarks/results/NAME.json]``
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from defix_sumo.io_utils import read_json
from defix_sumo.stage2.acceptance import paired_change
from defix_sumo.stage2.report import last_kept, table_rows

SCORES = ("rc", "is", "ds")


def _row_means(runs: list[Path]) -> dict[str, dict[str, list[float]]]:
    """label → "set score" → the value of every run that has the row (DeFIX rows as 'DeFIX')."""
    values: dict[str, dict[str, list[float]]] = {}
    for run in runs:
        rows = table_rows(run)
        if not any(label.startswith("DeFIX") for label, _ in rows):  # every policy rejected:
            rows += [(f"DeFIX{label}", by_set) for label, by_set in rows if label == "IL"]  # = IL
        for label, by_set in rows:
            label = "DeFIX (last kept)" if label.startswith("DeFIX") else label
            for s, summary in by_set.items():
                for k in SCORES:
                    values.setdefault(label, {}).setdefault(f"{s} {k}", []).append(
                        float(summary["mean"][k])
                    )
    return values


def _against_il(run: Path) -> dict[str, dict[str, float | int]]:
    last = last_kept(run)
    out: dict[str, dict[str, float | int]] = {}
    if last is None:
        return out
    for eval_dir in sorted(last.glob("eval_*")):
        s = eval_dir.name.removeprefix("eval_")
        il = read_json(run / "baselines" / "il" / s / "summary.json")
        mine = read_json(eval_dir / "summary.json")
        if not (isinstance(il, dict) and isinstance(mine, dict)):
            continue
        rc, ds = paired_change(il, mine, "rc"), paired_change(il, mine, "ds")
        out[s] = {
            "runs": ds["pairs"],
            "d_rc": rc["mean_delta"],
            "se_rc": rc["se_delta"],
            "d_ds": ds["mean_delta"],
            "se_ds": ds["se_delta"],
        }
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--out", type=Path, default=None, help="write the figures as JSON")
    args = ap.parse_args()
    runs: list[Path] = args.runs
    rows = _row_means(runs)
    columns = sorted(
        {c for r in rows.values() for c in r},
        key=lambda c: (c.split()[0] != "short", c.split()[0], SCORES.index(c.split()[1])),
    )
    print(f"Table II over {len(runs)} runs (mean ± std of the runs' means)\n")
    print("| agent | " + " | ".join(columns) + " |")
    print("|---|" + "---|" * len(columns))
    for label, cells in rows.items():
        shown = [
            (
                f"{np.mean(cells[c]):.3f} ± {np.std(cells[c]):.3f}"
                if c.endswith(" is")
                else f"{np.mean(cells[c]):.2f} ± {np.std(cells[c]):.2f}"
            )
            if c in cells
            else "—"
            for c in columns
        ]
        print(f"| {label} | " + " | ".join(shown) + " |")
    print("\n| run | validation verdict | set | runs | ΔRC ± SE against IL | ΔDS ± SE against IL |")
    print("|---|---|---|---|---|---|")
    per_run = {}
    for run in runs:
        verdicts = [
            (a.get("policy"), a.get("accepted"), a.get("mean_delta_ds"), a.get("se_delta_ds"))
            for a in (read_json(p) for p in sorted(run.glob("iter_*/accept.json")))
            if isinstance(a, dict)
        ]
        verdict = "; ".join(
            f"{'kept' if ok else 'rejected'} {d:+.2f} ± {se:.2f}" for _, ok, d, se in verdicts
        )
        against = _against_il(run)
        per_run[run.name] = {"verdicts": verdicts, "against_il": against}
        for s, d in against.items():
            print(
                f"| {run.name} | {verdict} | {s} | {d['runs']} | {d['d_rc']:+.2f} ± "
                f"{d['se_rc']:.2f} | {d['d_ds']:+.2f} ± {d['se_ds']:.2f} |"
            )
    if args.out is not None:
        args.out.write_text(json.dumps({"rows": rows, "runs": per_run}, indent=1) + "\n")


if __name__ == "__main__":
    main()
