"""Where an evaluation's misses lie against the hindsight ceiling of ``pass_ceiling.py``.

``pass_ceiling.py`` replays every start ``evaluate`` drives (mini-scenario file × seed) with
privileged wait-then-pass plans and records the first plan that passes. This joins that record
with the per-episode results of one or more ``evaluate`` runs on the same files and seeds
(``EVAL_DIR/routes/*.json``) and splits each run's successes by what the start demanded:

* ``at once``   — a plain pass with no wait succeeds;
* ``wait``      — a plain pass succeeds only after braking k ≥ 1 decisions (an oncoming car first);
* ``other``     — only a plan of another family (closing up first, cutting in early) succeeds;
* ``none``      — no plan tried succeeds (the ceiling's misses).

    python benchmarks/ceiling_compare.py CEILING_JSON EVAL_DIR [EVAL_DIR ...]
"""

from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path

CLASSES = ("at once", "wait", "other", "none")


def start_class(entry: dict) -> str:
    """What a start demanded (the module docs' classes)."""
    if entry["wait"] is None:
        return "none"
    if entry.get("family", "wait") != "wait":
        return "other"
    return "at once" if entry["wait"] == 0 else "wait"


def compare(
    ceiling: dict, eval_dir: Path, misses: dict[str, collections.Counter] | None = None
) -> dict[str, tuple[int, int]]:
    """(successes, episodes) per start class for one evaluation directory.

    ``misses``, when given, gathers each class's failed episodes by how they ended.
    """
    by_start = {
        (e["scenario"].removesuffix(".rou.xml"), e["seed"]): e for e in ceiling["starts_detail"]
    }
    counts: dict[str, list[int]] = collections.defaultdict(lambda: [0, 0])
    for path in sorted((eval_dir / "routes").glob("*.json")):
        result = json.loads(path.read_text())
        entry = by_start.get((result["route_id"].removeprefix("mini_"), result["seed"]))
        if entry is None:
            continue  # a file or seed the ceiling did not search
        c = counts[start_class(entry)]
        c[0] += bool(result.get("success"))
        c[1] += 1
        if misses is not None and not result.get("success"):
            misses.setdefault(start_class(entry), collections.Counter())[
                result.get("termination") or "?"
            ] += 1
    return {k: (counts[k][0], counts[k][1]) for k in CLASSES}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ceiling", type=Path)
    parser.add_argument("evals", type=Path, nargs="+")
    args = parser.parse_args()
    ceiling = json.loads(args.ceiling.read_text())
    starts = collections.Counter(start_class(e) for e in ceiling["starts_detail"])
    print(f"{'':28s}" + "".join(f"{k:>14s}" for k in CLASSES) + f"{'all':>14s}")
    print(
        f"{'starts':28s}"
        + "".join(f"{starts[k]:>14d}" for k in CLASSES)
        + f"{sum(starts.values()):>14d}"
    )
    misses: dict[str, collections.Counter] = {}
    for eval_dir in args.evals:
        row = compare(ceiling, eval_dir, misses)
        won = sum(s for s, _ in row.values())
        n = sum(m for _, m in row.values())
        cells = "".join(f"{f'{s}/{m}':>14s}" for s, m in row.values())
        print(f"{str(eval_dir)[-28:]:28s}{cells}{f'{won}/{n} {100 * won / max(n, 1):.1f}%':>14s}")
    print("misses by how they ended (all evaluations):")
    for cls in CLASSES:
        if misses.get(cls):
            print(f"  {cls:8s} " + ", ".join(f"{k} {v}" for k, v in misses[cls].most_common()))


if __name__ == "__main__":
    main()
