"""Ship a Stage 1 run's chosen IL round as ``models/il``: weights, config, metrics and its card.

``ship_il(run, out)`` takes the checkpoint ``OUT/selection.json`` names (the round that drove
best on the validation routes, and of it the training seed that drove best), saves its weights
alone (no optimizer state, no machine path), copies its ``config.yaml`` and ``metrics.json``, and
writes ``model.json`` (command, commit, the validation table that chose it, the data, sha256,
machine) and ``README.md`` (the card a user reads first, with the run's Table I rows where the
run scored them). Why a verb: the card must come from the run's files, never be typed by hand,
and a reader must be able to repeat it on their own run.
"""

from __future__ import annotations

import hashlib
import shutil
from pathlib import Path
from typing import Any

from defix_sumo.io_utils import atomic_write_bytes, atomic_write_json, read_json, relative_within
from defix_sumo.provenance import git_commit, machine_description, shown_path
from defix_sumo.resources import ResourceError
from defix_sumo.stage1.run import brake_cell

IL_FILES = ("config.yaml", "metrics.json")


def _json(path: Path, what: str) -> dict[str, Any]:
    data = read_json(path)
    if not isinstance(data, dict):
        raise ResourceError(f"{path}: {what} missing or not a JSON object (a finished stage1 run?)")
    return data


def ship_il(
    run: Path,
    out: Path,
    commit: str | None = None,
    config_name: str = "STAGE1.yaml",
    train_config_name: str = "il.yaml",
) -> dict[str, Any]:
    """Ship ``run``'s selected IL checkpoint to ``out``; returns the card (``model.json``)."""
    from defix_sumo.agents.checkpoint import build_model, load_checkpoint, save_checkpoint
    from defix_sumo.agents.il_net import KIND
    from defix_sumo.data.dataset_store import DatasetStore

    run, out = Path(run), Path(out)
    selection = _json(run / "selection.json", "the validation pick")
    table = read_json(run / "table.json")
    ckpt = Path(selection["selected_checkpoint"])
    if not ckpt.is_absolute() and not ckpt.exists():
        ckpt = run / ckpt
    if not ckpt.is_file():
        raise ResourceError(f"{ckpt}: the selected checkpoint of {run} is missing")
    loaded = load_checkpoint(ckpt, KIND)
    out.mkdir(parents=True, exist_ok=True)
    for name in IL_FILES:
        if not (ckpt.parent / name).is_file():
            raise ResourceError(f"{ckpt.parent / name}: missing beside the selected checkpoint")
        shutil.copy(ckpt.parent / name, out / name)
    save_checkpoint(
        out / "best.pt",
        build_model(loaded),
        loaded.kind,
        loaded.model_kwargs,
        config={k: v for k, v in (loaded.config or {}).items() if k != "data_root"},
        metrics=loaded.metrics,
        raster_channels=loaded.raster_channels,
    )
    digest = hashlib.sha256((out / "best.pt").read_bytes()).hexdigest()
    rounds = [
        {
            "agent": r["agent"],
            "dataset": r.get("dataset"),
            "rc": r["mean"]["rc"],
            "is": r["mean"]["is"],
            "ds": r["mean"]["ds"],
            "ds_std": r["std_over_seeds"]["ds"],
            "spread_over": r.get("spread_over", "evaluation seeds"),
            "ds_by_train_seed": {
                str(p["train_seed"]): p["mean"]["ds"] for p in r.get("per_seed", [])
            },
            "brake": r.get("brake"),
        }
        for r in selection["rounds"]
    ]
    chosen = next(r for r in selection["rounds"] if r["agent"] == selection["selected"])
    seed = next(
        (p["train_seed"] for p in chosen.get("per_seed", []) if p["checkpoint"] == str(ckpt)),
        None,
    )
    reference = selection.get("reference")
    card: dict[str, Any] = {
        "name": out.name,
        "kind": KIND,
        "what": f"the Stage 1 IL brake agent: round {selection['selected']}"
        + (f", training seed {seed}" if seed is not None else "")
        + ", chosen by closed-loop DS on the validation routes",
        "selection": {
            k: selection.get(k)
            for k in ("validation_routes", "route_files", "seeds", "train_seeds", "rule")
        }
        | {
            "selected": selection["selected"],
            "train_seed": seed,
            "rounds": rounds,
            "reference": None
            if not reference
            else {
                "agent": reference["agent"],
                "rc": reference["mean"]["rc"],
                "is": reference["mean"]["is"],
                "ds": reference["mean"]["ds"],
            },
        },
        "command": f"python -m defix_sumo stage1 --out {shown_path(run)} "
        f"--config {config_name} --train-config {train_config_name}",
        "ship_command": f"python -m defix_sumo ship-il {shown_path(run)} --out {shown_path(out)}",
        "commit": commit or git_commit(),
        "config": f"config.yaml (train-il {train_config_name}); stage1 {config_name}",
        "checkpoint": {
            "from": relative_within(ckpt, run),
            "epoch_metrics": loaded.metrics,
        },
        "metrics": (read_json(out / "metrics.json") or {}).get("best", {}),
        "dataset": DatasetStore(run / "data").counts,
        "scores": _scores(table),
        "sha256": digest,
        "bytes": (out / "best.pt").stat().st_size,
        "machine": machine_description(),
    }
    atomic_write_json(out / "model.json", card)
    atomic_write_bytes(out / "README.md", model_card_markdown(card).encode())
    return card


def _scores(table: Any) -> list[dict[str, Any]]:
    """The run's Table I rows (every agent it scored on the reported sets)."""
    if not isinstance(table, dict):
        return []
    keep = ("route_set", "agent", "mean", "std_over_seeds", "runs", "brake", "per_km")
    return [{k: row.get(k) for k in keep} for row in table.get("rows", [])]


def model_card_markdown(card: dict[str, Any]) -> str:
    """The README of a shipped IL model, from its ``model.json``."""
    sel = card["selection"]
    lines = [
        f"# models/{card['name']} — the Stage 1 IL brake agent",
        "",
        "The imitation-learning agent of DeFIX's Stage 1: a brake classifier over the bird's-eye",
        "raster, the target waypoint and the 6 s speed history (CNN 512 + target 64 + speed LSTM",
        "128 = 704 → FC → sigmoid); steering and throttle come from the shared PID controllers.",
        f"It is {card['what'].removeprefix('the Stage 1 IL brake agent: ')}.",
        "",
        "```bash",
        f"python -m defix_sumo evaluate --agent il --checkpoint models/{card['name']}/best.pt "
        f"--routes short --workers 2 --out runs/il_short",
        "```",
        "",
        "| file | what |",
        "|---|---|",
        f"| `best.pt` | the checkpoint (kind `{card['kind']}`, {card['bytes'] / 2**20:.1f} MB, "
        "weights only; sha256 in `model.json`) |",
        "| `config.yaml` | its `train-il` config |",
        "| `metrics.json` | per-epoch training and open-loop validation metrics, its held-out "
        "routes |",
        "| `model.json` | commands, commit, data, the validation table that chose it, scores, "
        "machine |",
        "",
        "## How it was made and chosen",
        "",
        f"- made by `{card['command']}` at commit `{card['commit']}`, shipped by "
        f"`{card['ship_command']}`, on a {card['machine']}.",
        "- data: " + ", ".join(f"{k} {v:,}" for k, v in card["dataset"].items()) + " samples.",
        f"- every round below was driven on `{sel['validation_routes']}` "
        f"({len(sel['route_files'] or [])} routes × seeds {sel['seeds']}) once per training "
        f"seed {sel.get('train_seeds') or [0]}; rule: {sel['rule']}.",
        "",
        "| round | trained on | RC | IS | DS | DS by training seed | brake R / P (moving) |",
        "|---|---|---|---|---|---|---|",
    ]
    ref = sel.get("reference")
    if ref:
        lines.append(
            f"| {ref['agent']} (privileged) | N/A | {ref['rc']:.2f} | {ref['is']:.3f} "
            f"| {ref['ds']:.2f} | — | 1.00 / 1.00 |"
        )
    for r in sel["rounds"]:
        brake = r.get("brake") or {}
        by_seed = " / ".join(f"{v:.1f}" for v in r["ds_by_train_seed"].values()) or "—"
        mark = " **(shipped)**" if r["agent"] == sel["selected"] else ""
        lines.append(
            f"| {r['agent']}{mark} | {r['dataset'] or '—'} | {r['rc']:.2f} | {r['is']:.3f} "
            f"| {r['ds']:.2f} ± {r['ds_std']:.2f} | {by_seed} | {brake_cell(brake)} |"
        )
    if card["scores"]:
        lines += [
            "",
            "## Scores (never trained or selected on)",
            "",
            "All routes × the run's evaluation seeds; ± is the standard deviation of the per-seed",
            "means. Infractions per km of the distance driven.",
            "",
            "| set | agent | RC | IS | DS | runs | brake R / P (moving) | brake onsets R / P "
            "| red lights / km | vehicle collisions / km | walker collisions / km |",
            "|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for row in card["scores"]:
            m, s = row["mean"], row["std_over_seeds"]
            brake, per_km = row.get("brake") or {}, row.get("per_km") or {}
            lines.append(
                f"| `{row['route_set']}` | {row['agent']} | {m['rc']:.2f} | {m['is']:.3f} "
                f"| {m['ds']:.2f} ± {s['ds']:.2f} | {row['runs']} "
                f"| {brake_cell(brake)} | {brake_cell(brake, onsets=True)} "
                f"| {per_km.get('red_light', 0.0):.2f} "
                f"| {per_km.get('collision_vehicle', 0.0):.2f} "
                f"| {per_km.get('collision_pedestrian', 0.0):.2f} |"
            )
    lines += [
        "",
        "## Intended use and limits",
        "",
        "- Use: Stage 1's IL agent on its own, and the agent a Stage 2 run starts from",
        f"  (`il_checkpoint: models/{card['name']}/best.pt` in a `loop` config).",
        "- It never changes lanes: behind a stuck car or a box it waits until the route's",
        "  blocked timer ends it, as the autopilot does. That is the failure Stage 2 fixes.",
        "- Built for the bundled town's raster sensor (10 channels, 128 × 128 at 0.4 m/px): the",
        "  agent refuses a sensor with other channels or size.",
        "- Its brake agreement with the autopilot's rules while moving is in the tables above",
        "  (recall / precision); docs/results.md says where and why it differs.",
        "",
    ]
    return "\n".join(lines)
