"""Ship one loop iteration's DeFIX agent as a self-contained folder with its model card.

``ship(run, iteration, out)`` copies what the iteration's evaluation drove — the policy library
as it stood then (each policy's ``best.pt``, ``config.yaml``, ``metrics.json``, learning curve),
the mini-scenarios each policy trained on, and the iteration's policy classifier — into ``out``,
and writes ``model.json`` (commands, commit, the loop's config and picks, sha256 of every
checkpoint, the evaluation with its spread) and ``README.md`` (the model card a user reads first).

Why a verb and not a script: a shipped agent is a result users rely on; making it must be one
command a reader can repeat on their own run, and the card must come from the run's files, never
be typed by hand. Shipped files name no path of the machine that made them: every path that
pointed into the run is rewritten relative to it (minis: ``minis/<kind>/<file>``).
"""

from __future__ import annotations

import hashlib
import re
import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary
from defix_sumo.io_utils import atomic_write_bytes, atomic_write_json, read_json, relative_within
from defix_sumo.provenance import cpu_model, git_commit, machine_description, shown_path
from defix_sumo.resources import ResourceError, project_root, resolve_routes
from defix_sumo.stage2.loop import set_label

POLICY_FILES = ("best.pt", "config.yaml", "metrics.json", "learning_curve.png")
CLASSIFIER_FILES = ("best.pt", "metrics.json", "confusion.png")
_MCAP_PATH = re.compile(r'[^\s"<>]+\.mcap')
REPRODUCE_RUNS = 3
"""Runs of the loop's own evaluation the card keeps for a user (and a test) to drive again."""
REPRODUCED_KEYS = ("steps", "rc", "is", "ds", "termination", "infractions", "driven_by_policy")
"""What a run kept in the card must come out as again (``infractions`` in full)."""


def _need(path: Path, what: str) -> Path:
    if not path.exists():
        raise ResourceError(f"{path}: {what} not found (is this a finished loop iteration?)")
    return path


def _json(path: Path, what: str) -> dict[str, Any]:
    data = read_json(_need(path, what))
    if not isinstance(data, dict):
        raise ResourceError(f"{path}: {what} is not a readable JSON object")
    return data


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _relative_strings(value: Any, renames: dict[str, str], run: Path) -> Any:
    """``value`` with every string path into ``run`` made relative (``renames`` first)."""
    if isinstance(value, dict):
        return {k: _relative_strings(v, renames, run) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return type(value)(_relative_strings(v, renames, run) for v in value)
    if isinstance(value, str) and ("/" in value or "\\" in value):
        if value in renames:
            return renames[value]
        if Path(value).is_absolute():
            inside_run = relative_within(value, run)
            return inside_run if inside_run != value else relative_within(value, project_root())
    return value


def _library_at(run: Path, iteration: int) -> list[PolicyEntry]:
    """The policies the iteration's agent had: those iterations 0..K trained and kept."""
    library = PolicyLibrary(_need(run / "lib" / "manifest.json", "policy library").parent)
    by_name = {e.name: e for e in library.entries()}
    entries = []
    for k in range(iteration + 1):
        scores = _json(run / f"iter_{k}" / "scores.json", f"iteration {k}'s scores")
        if not scores.get("accepted", True):
            if k == iteration:
                raise ResourceError(
                    f"{run / f'iter_{k}'}: its policy was rejected on the validation routes "
                    f"({scores.get('why')}); ship an iteration whose policy was kept"
                )
            continue
        kind = _json(run / f"iter_{k}" / "pick.json", f"iteration {k}'s pick").get("kind")
        if kind:
            name = f"{kind}_iter{k}"
            if name not in by_name:
                raise ResourceError(f"{library.manifest_path}: no policy {name!r} (iteration {k})")
            entries.append(by_name[name])
    return entries


def _il_of(run: Path) -> str:
    """The IL checkpoint the run's policies read: its library's record, else its config's."""
    import yaml

    recorded = PolicyLibrary(run / "lib").il_checkpoint
    if recorded:
        return relative_within(recorded, project_root())
    cfg = yaml.safe_load(_need(run / "config.yaml", "loop config").read_text()) or {}
    il = cfg.get("il_checkpoint") if isinstance(cfg, dict) else None
    if not il:
        raise ResourceError(f"{run / 'config.yaml'}: names no il_checkpoint")
    return relative_within(str(il), project_root())


def _ship_minis(entry: PolicyEntry, run: Path, out: Path) -> dict[str, str]:
    """Copy a policy's training minis to ``out/minis/<kind>/``; old path → shipped path."""
    from defix_sumo.sim.mini_scenario import MINI_PREFIX

    renames = {}
    for raw in entry.scenarios:
        # a path as train-rl recorded it: absolute, or relative to where the loop ran
        src = Path(raw)
        if not src.is_file() and (run / "lib" / raw).is_file():
            src = run / "lib" / raw  # a run started from a shipped agent: its library's minis
        if not src.is_file():
            src = _need(run / raw, f"training mini of {entry.name}")
        dst = Path("minis") / entry.scenario_kind / src.name
        text = src.read_text()
        if MINI_PREFIX not in text:
            raise ResourceError(f"{src}: not a mini-scenario (no {MINI_PREFIX}* params)")
        # the source log, in the header comment and in its param: relative to the run
        text = _MCAP_PATH.sub(lambda m: relative_within(m.group(0), run), text)
        (out / dst).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(out / dst, text.encode())
        renames[raw] = dst.as_posix()
        renames[str(src)] = dst.as_posix()
    return renames


def _ship_checkpoint(src: Path, dst: Path, renames: dict[str, str], run: Path) -> None:
    """Copy a checkpoint with the paths in its config and metrics made relative."""
    import torch

    raw = torch.load(src, map_location="cpu", weights_only=True)
    for key in ("config", "metrics", "extra"):
        if key in raw:
            raw[key] = _relative_strings(raw[key], renames, run)
    dst.parent.mkdir(parents=True, exist_ok=True)
    torch.save(raw, dst)


def ship(
    run: Path,
    iteration: int,
    out: Path,
    commit: str | None = None,
    config_name: str = "CONFIG.yaml",
) -> dict[str, Any]:
    """Ship loop ``run``'s iteration ``iteration`` to ``out``; returns the card (``model.json``).

    ``config_name``: the loop config the run was started with, for the card's command (the run
    keeps the config's content in ``config.yaml``, not its name).
    """
    run, out = Path(run), Path(out)
    it = _need(run / f"iter_{iteration}", f"iteration {iteration}")
    _need(it / "scores.json", f"iteration {iteration}'s scores")
    clf_dir = _need(it / "classifier", f"iteration {iteration}'s policy classifier")
    entries = _library_at(run, iteration)
    out.mkdir(parents=True, exist_ok=True)
    lib = PolicyLibrary(out)
    lib.set_il_checkpoint(_il_of(run))
    for entry in entries:
        src_dir = run / "lib" / entry.name
        renames = _ship_minis(entry, run, out)
        for name in POLICY_FILES:
            src = src_dir / name
            if not src.is_file():
                continue
            dst = out / entry.name / name
            if name == "best.pt":
                _ship_checkpoint(src, dst, renames, run)
            elif name == "metrics.json":
                atomic_write_json(dst, _relative_strings(_json(src, "metrics"), renames, run))
            else:
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, dst)
        lib.add(replace(entry, scenarios=[renames.get(s, s) for s in entry.scenarios]))
    for name in CLASSIFIER_FILES:
        src = clf_dir / name
        if name == "best.pt":
            _ship_checkpoint(
                _need(src, "classifier checkpoint"), out / "classifier" / name, {}, run
            )
        elif src.is_file():
            (out / "classifier").mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, out / "classifier" / name)
    card = model_card(run, iteration, out, commit or git_commit(), config_name)
    atomic_write_json(out / "model.json", card)
    atomic_write_bytes(out / "README.md", render_card(card, out).encode())
    return card


def model_card(
    run: Path, iteration: int, out: Path, commit: str, config_name: str = "CONFIG.yaml"
) -> dict[str, Any]:
    """``model.json``: what made the shipped agent and how it scored, from the run's files."""
    run_name, out_name = shown_path(run), shown_path(out)
    import yaml

    cfg = yaml.safe_load(_need(run / "config.yaml", "loop config").read_text())
    if not isinstance(cfg, dict):
        raise ResourceError(f"{run / 'config.yaml'}: not a loop config mapping")
    it = run / f"iter_{iteration}"
    policies = {}
    for entry in PolicyLibrary(out).entries():
        m = _json(out / entry.name / "metrics.json", f"metrics of {entry.name}")
        policies[entry.name] = {
            "scenario_kind": m.get("scenario_kind"),
            "frames": m.get("frames"),
            "wall_s": round(float(m.get("wall_s", 0.0)), 1),
            "train_minis": len(m.get("scenarios", [])),
            "training_success": m.get("best_eval_success_rate"),
        }
    clf = _json(out / "classifier" / "metrics.json", "classifier metrics")
    best, names = clf["best"], clf["class_names"]
    evaluation = {}
    for set_name in cfg.get("eval_sets", []):
        label = set_label(set_name)
        path = it / f"eval_{label}" / "summary.json"
        if not path.is_file():
            continue
        summ = _json(path, f"{set_name} evaluation")
        evaluation[label] = {
            "command": (
                f"python -m defix_sumo evaluate --agent defix --library {out_name} "
                f"--routes {set_name} --seeds {','.join(map(str, cfg['eval_seeds']))} --workers 2"
            ),
            "runs": len(summ.get("routes", [])),
            "mean": summ["mean"],
            "std": summ["std"],
            "per_seed_mean": summ.get("per_seed_mean"),
            "source": f"iter_{iteration}/eval_{label}/summary.json",
        }
    picks = {}
    for k in range(iteration + 1 + len(_rejected_after(run, iteration))):
        pick = _json(run / f"iter_{k}" / "pick.json", f"iteration {k}'s pick")
        picks[f"iter_{k}"] = {key: pick.get(key) for key in ("kind", "occurrences", "candidates")}
        verdict = run / f"iter_{k}" / "accept.json"
        if verdict.is_file():
            picks[f"iter_{k}"]["validation"] = _json(verdict, f"iteration {k}'s verdict").get("why")
    return {
        "what": (
            f"the DeFIX agent of `loop` iteration {iteration}: IL ({cfg.get('il_checkpoint')}) + "
            f"{len(policies)} RL policies + the policy classifier"
        ),
        "commit": commit,
        "machine": machine_description(),
        "command": [
            f"python -m defix_sumo loop --config {config_name} --run {run_name}"
            + _start_flag(run)
            + _iterations_flag(run, cfg),
            f"python -m defix_sumo ship {run_name} --iteration {iteration} --out {out_name}",
        ],
        "loop": {"config": _shown_config(cfg), "iteration": iteration, "picks": picks},
        "policies": policies,
        "classifier": {
            "classes": names,
            "label_rule": clf["config"].get("label_rule"),
            "epochs": clf["config"].get("epochs"),
            "train_counts": clf.get("train_counts"),
            "held_out_counts": clf.get("held_out_counts"),
            "best_epoch": best["epoch"],
            "held_out_macro_recall": round(best["macro_recall"], 4),
            "held_out_recall": {n: round(best[n]["recall"], 4) for n in names},
            "held_out_precision": {n: round(best[n]["precision"], 4) for n in names},
            "wall_s": round(float(clf.get("wall_s", 0.0)), 1),
            "held_out": f"IL drives of the {cfg.get('classifier_held_out')} routes",
        },
        "sha256": {
            f.relative_to(out).as_posix(): _sha256(f) for f in sorted(out.glob("*/best.pt"))
        },
        "evaluation": evaluation,
        "reproduce": _reproduce(it, cfg),
    }


def _rejected_after(run: Path, iteration: int) -> list[int]:
    """The iterations after ``iteration`` that were rejected, up to the next kept or unfinished one.

    Why on the card: each tried a kind on this very agent and lost, so a loop that goes on from
    it (``loop --from``) must not try them again, as the unbroken run does not.
    """
    rejected: list[int] = []
    k = iteration + 1
    while True:
        scores = read_json(run / f"iter_{k}" / "scores.json")
        if not (isinstance(scores, dict) and scores.get("accepted") is False):
            return rejected
        if not (run / f"iter_{k}" / "pick.json").is_file():
            return rejected
        rejected.append(k)
        k += 1


def _shown_config(cfg: dict[str, Any]) -> dict[str, Any]:
    """The loop config as a card shows it: an evaluation cache folder by its name only.

    The cache decides no figure (a run reused from it is the run driven again), and its folder
    is a directory of the machine that made the agent.
    """
    cache = cfg.get("eval_cache")
    if isinstance(cache, str) and cache not in ("auto", "off"):
        return {**cfg, "eval_cache": shown_path(Path(cache))}
    return cfg


def _start_flag(run: Path) -> str:
    """`` --from SHIPPED`` when the run started from a shipped agent (``start.json``)."""
    from defix_sumo.stage2.loop_start import START_RECORD

    record = read_json(run / START_RECORD)
    return f" --from {record['from']}" if isinstance(record, dict) and "from" in record else ""


def _iterations_flag(run: Path, cfg: dict[str, Any]) -> str:
    """`` --iterations N`` when the run was given fewer iterations than its config allows.

    ``loop.json`` says so (``stopped``: "N iterations done"); the card's command must be the one
    that makes these files.
    """
    done = read_json(run / "loop.json")
    stopped = str(done.get("stopped", "")) if isinstance(done, dict) else ""
    match = re.fullmatch(r"(\d+) iterations done", stopped)
    if match and int(match.group(1)) != int(cfg.get("iterations", 0)):
        return f" --iterations {match.group(1)}"
    return ""


def _reproduce(it: Path, cfg: dict[str, Any]) -> dict[str, Any]:
    """A few of the iteration's evaluation runs, outcome by outcome, to be driven again.

    Why: a shipped agent that does not drive as the loop saw it drive (a missing file, a
    changed default, a runtime that decides otherwise) would carry the loop's scores without
    earning them. The runs kept are of the first evaluation set and seed, those where an RL
    policy drove first (they exercise the classifier and the library), the quickest first.
    """
    sets = cfg.get("eval_sets") or []
    seeds = cfg.get("eval_seeds") or [0]
    if not sets:
        return {}
    label = set_label(sets[0])
    summary = _json(it / f"eval_{label}" / "summary.json", f"{sets[0]} evaluation")
    _, files = resolve_routes(str(sets[0]))
    by_id = {f.name.removesuffix(".rou.xml"): f for f in files}
    runs = [
        r
        for r in summary.get("routes", [])
        if r.get("seed") == seeds[0] and not r.get("failed") and r["route_id"] in by_id
    ]

    def only_il(r: dict[str, Any]) -> bool:
        return set(r.get("driven_by_policy") or {"il": 0}) <= {"il"}

    runs.sort(key=lambda r: (only_il(r), float(r.get("wall_s", 0.0)), r["route_id"]))
    return {
        "cpu": cpu_model(),  # the shipping machine's: as a rule the one that ran the loop
        "runs": [
            {
                "route_file": relative_within(by_id[r["route_id"]], project_root()),
                "route_id": r["route_id"],
                "seed": r["seed"],
                **{k: r.get(k) for k in REPRODUCED_KEYS},
            }
            for r in runs[:REPRODUCE_RUNS]
        ],
    }


def _score_cell(ev: dict[str, Any], key: str) -> str:
    mean, std = ev["mean"].get(key), ev["std"].get(key)
    if mean is None:
        return "–"
    return f"{mean:.2f} ± {std:.2f}" if std is not None else f"{mean:.2f}"


def render_card(card: dict[str, Any], out: Path) -> str:
    """``README.md`` of a shipped agent, after the Hugging Face model-card headings."""
    cfg = card["loop"]["config"]
    lines = [
        f"# {out.name} — {card['what']}",
        "",
        "## Use",
        "",
        "```bash",
        f"python -m defix_sumo evaluate --agent defix --library {shown_path(out)} --routes short "
        "--workers 2 --out runs/defix_short",
        "```",
        "",
        "Intended use: the DeFIX agent of this project's SUMO town and route sets — the IL brake",
        "agent plus the RL policies below, one chosen at each step by the policy classifier from",
        "sensor inputs only. Not a driving policy for anything but this simulator and town.",
        "",
        "## How it was made",
        "",
        *[f"{i + 1}. `{c}`" for i, c in enumerate(card["command"])],
        "",
        f"Commit `{card['commit']}`; machine: {card['machine']}. Loop picks (the failure kind each "
        "iteration tried, and its verdict; those after this agent's iteration were rejected):",
        "",
        *[
            f"- {k}: {v.get('kind') or 'none'} ({v.get('occurrences') or 0} occurrences)"
            + (f"; {v['validation']}" if v.get("validation") else "")
            for k, v in card["loop"]["picks"].items()
        ],
        "",
        "## Files",
        "",
        "| file | what |",
        "|---|---|",
        "| `manifest.json` | the policy library (kinds, training minis, success, checkpoints) |",
        *[
            f"| `{name}/` | policy for {p['scenario_kind']}: `best.pt`, `config.yaml`, "
            f"`metrics.json` ({p['train_minis']} training minis, {p['frames']} frames, "
            f"{p['wall_s']} s) |"
            for name, p in card["policies"].items()
        ],
        "| `minis/<kind>/*.rou.xml` | the mini-scenarios each policy trained on (route XML) |",
        "| `classifier/` | the policy classifier (`best.pt`, `metrics.json`, `confusion.png`) |",
        "| `model.json` | this card's data: config, picks, sha256 of every checkpoint, scores |",
        "",
        "## Policy classifier (held out: " + str(card["classifier"]["held_out"]) + ")",
        "",
        "| class | recall | precision |",
        "|---|---|---|",
        *[
            f"| {n} | {card['classifier']['held_out_recall'][n]:.3f} | "
            f"{card['classifier']['held_out_precision'][n]:.3f} |"
            for n in card["classifier"]["classes"]
        ],
        "",
        "## Scores",
        "",
        f"Routes and seeds never trained on (`eval_sets` {cfg.get('eval_sets')}, seeds "
        f"{cfg.get('eval_seeds')}); mean ± std over routes × seeds:",
        "",
        "| set | runs | DS | RC | IS |",
        "|---|---|---|---|---|",
        *[
            f"| {s} | {ev['runs']} | {_score_cell(ev, 'ds')} | "
            f"{_score_cell(ev, 'rc')} | {_score_cell(ev, 'is')} |"
            for s, ev in card["evaluation"].items()
        ],
        "",
        "## Drive it again",
        "",
        "Runs of the loop's own evaluation, which this folder reproduces (on the CPU model "
        f"that made them, {card.get('reproduce', {}).get('cpu', 'unrecorded')}, exactly; "
        "`tests/models/test_shipped_defix_agent.py`):",
        "",
        "| command | steps | RC | DS |",
        "|---|---|---|---|",
        *[
            f"| `python -m defix_sumo evaluate --agent defix --library {shown_path(out)} "
            f"--routes {r['route_file']} --seeds {r['seed']} --out runs/again` | {r['steps']} | "
            f"{r['rc']:.2f} | {r['ds']:.2f} |"
            for r in card.get("reproduce", {}).get("runs", [])
        ],
        "",
        "## Limits",
        "",
        "- The RL policies know only the failure kinds the loop picked; every other hazard is",
        "  the IL agent's.",
        "- Scores come from one loop run on one host; torch kernels on another CPU may differ.",
        "",
    ]
    return "\n".join(lines)
