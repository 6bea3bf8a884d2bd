"""Start a loop run from a shipped DeFIX agent: its iterations become the run's first ones.

Why: the loop is endless by design (each iteration adds a policy), but one run of it is bounded
by the time a machine is free for it: the full-scale loop takes about 2 h 35 min on 2 cores. A
shipped agent (``ship RUN --iteration K``) carries what the next iteration needs — the policy
library, the minis each policy trained on, the classifier and the card's picks (which kind each
iteration tried, and whether it was kept) — so ``loop --from SHIPPED`` lays these out as the
run's finished iterations 0..K. Iteration K + 1 is then the one an unbroken run makes: its
current agent is the shipped one, its pick skips the kinds covered or tried, its classifier
retrains from scratch on every policy's minis. What a shipped folder does not hold, drives, are
driven again (same seeds, same drives); the loop drives the shipped agent's evaluation first
and records in ``RUN/start.json`` whether it came out as the card says.

This module only lays out files; :func:`defix_sumo.stage2.loop.run_loop` drives.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from defix_sumo.agents.policy_library import PolicyLibrary
from defix_sumo.config import ConfigError
from defix_sumo.errors import RunDirError
from defix_sumo.io_utils import atomic_write_json, read_json
from defix_sumo.provenance import shown_path

START_RECORD = "start.json"
"""``RUN/start.json``: where the run started from, and whether its evaluation reproduced."""
RUN_ONLY_KEYS = frozenset({"iterations", "workers", "backend", "ray_address", "eval_cache"})
"""Loop config keys that decide how long and where a run goes, not what it computes: a
continuation may change them without its figures differing from an unbroken run's."""


def shipped_card(shipped: Path) -> dict[str, Any]:
    """The card (``model.json``) of a shipped agent, checked to hold the loop's picks."""
    card = read_json(shipped / "model.json")
    picks = card.get("loop", {}).get("picks") if isinstance(card, dict) else None
    if not isinstance(card, dict) or not isinstance(picks, dict) or not picks:
        raise RunDirError(
            f"{shipped / 'model.json'}: not the card of a shipped DeFIX agent (expected a JSON "
            'object with "loop": {"picks": {"iter_0": ...}}, as the ship verb writes)'
        )
    return card


def last_iteration(card: dict[str, Any]) -> int:
    """N of a card whose picks are ``iter_0`` .. ``iter_N``."""
    return max(int(name.split("_")[1]) for name in card["loop"]["picks"])


def shipped_iteration(card: dict[str, Any]) -> int:
    """K, the iteration whose agent the card ships.

    Its picks may go on past K with the iterations after it that were rejected (``ship``); a
    card without ``loop.iteration`` ends at K.
    """
    return int(card["loop"].get("iteration", last_iteration(card)))


def agent_iteration(record: dict[str, Any]) -> int:
    """The shipped agent's iteration in a run's ``start.json``.

    A record without ``shipped_iteration`` laid out no iteration after the agent's: its last.
    """
    return int(record.get("shipped_iteration", int(record["iterations"]) - 1))


def config_differences(shipped: dict[str, Any], now: dict[str, Any]) -> dict[str, Any]:
    """Keys (not :data:`RUN_ONLY_KEYS`) whose value the continuing config changes."""
    return {
        key: {"shipped": shipped.get(key), "now": now.get(key)}
        for key in sorted(set(shipped) | set(now))
        if key not in RUN_ONLY_KEYS and shipped.get(key) != now.get(key)
    }


def start_from_shipped(
    shipped: Path, run_dir: Path, config: dict[str, Any], il_shown: str
) -> dict[str, Any]:
    """Lay ``shipped`` out as ``run_dir``'s iterations 0..K; returns ``start.json``.

    ``config``: the continuing loop config as a dict; ``il_shown``: its IL checkpoint as the
    library records it. Idempotent: a run already started from ``shipped`` is left as it is; a
    run started from elsewhere, or holding iterations of its own, is refused.
    """
    shipped = Path(shipped)
    shown = shown_path(shipped)
    card = shipped_card(shipped)
    record_path = run_dir / START_RECORD
    record = read_json(record_path)
    if isinstance(record, dict) and record.get("state") == "done":
        if record.get("from") != shown:
            raise ConfigError(
                f"{record_path}: this run started from {record.get('from')}, not {shown}; "
                "resume it without --from, or start a new --run"
            )
        return record
    if record is None and (any(run_dir.glob("iter_*")) or (run_dir / "lib").exists()):
        raise ConfigError(
            f"{run_dir}: already holds a loop run of its own; start from {shown} in a new --run"
        )
    recorded_il = PolicyLibrary(shipped).il_checkpoint
    if recorded_il is not None and recorded_il != il_shown:
        raise ConfigError(
            f"{shipped / 'manifest.json'}: its policies read {recorded_il}, but the loop's "
            f"config names il_checkpoint {il_shown}"
        )
    k_last, k_agent = last_iteration(card), shipped_iteration(card)
    if not 0 <= k_agent <= k_last:
        raise RunDirError(
            f"{shown}/model.json: loop.iteration {k_agent} is not one of its picks (0..{k_last})"
        )
    atomic_write_json(record_path, {"from": shown, "state": "copying"})
    for stale in [run_dir / "lib", *run_dir.glob("iter_*")]:  # an interrupted copy: again
        if stale.exists():
            shutil.rmtree(stale)
    _copy_library(shipped, run_dir / "lib")
    kept = set(PolicyLibrary(run_dir / "lib").names())
    differences = config_differences(card["loop"].get("config") or {}, config)
    # the verdicts after the agent bind only under the config they were made with: under
    # another one (a new recipe for a kind, say) those kinds are tried again
    k_laid = k_agent if differences else k_last
    for k in range(k_laid + 1):
        _lay_out_iteration(card, k, run_dir / f"iter_{k}", kept, shown)
    shutil.copytree(shipped / "classifier", run_dir / f"iter_{k_agent}" / "classifier")
    record = {
        "from": shown,
        "state": "done",
        "commit": card.get("commit"),
        "iterations": k_laid + 1,
        "shipped_iteration": k_agent,
        "retried": [
            card["loop"]["picks"][f"iter_{k}"].get("kind") for k in range(k_laid + 1, k_last + 1)
        ],
        "policies": sorted(kept),
        "config_differences": differences,
        "card_evaluation": {
            label: {"runs": ev.get("runs"), "mean": ev.get("mean")}
            for label, ev in (card.get("evaluation") or {}).items()
        },
    }
    atomic_write_json(record_path, record)
    return record


def _copy_library(shipped: Path, lib: Path) -> None:
    """The shipped library (policies and their minis) as the run's ``lib/``.

    Its manifest names each mini relative to its folder (``minis/KIND/FILE``), which the
    classifier's data drives resolve from ``lib/`` as they do from a shipped folder.
    """
    source = PolicyLibrary(shipped)
    entries = source.entries()
    for entry in entries:
        shutil.copytree(shipped / entry.name, lib / entry.name)
    if (shipped / "minis").is_dir():
        shutil.copytree(shipped / "minis", lib / "minis")
    target = PolicyLibrary(lib)
    target.set_il_checkpoint(source.il_checkpoint or "")
    for entry in entries:
        target.add(entry)


def _lay_out_iteration(card: dict[str, Any], k: int, it: Path, kept: set[str], shown: str) -> None:
    """``pick.json``, ``accept.json`` and ``scores.json`` of shipped iteration ``k``."""
    pick = dict(card["loop"]["picks"].get(f"iter_{k}") or {})
    kind = pick.get("kind")
    if not kind:
        raise RunDirError(f"{shown}/model.json: loop.picks.iter_{k} names no kind")
    name = f"{kind}_iter{k}"
    accepted = name in kept
    why = pick.pop("validation", None) or ("kept" if accepted else "rejected")
    it.mkdir(parents=True)
    atomic_write_json(it / "pick.json", {**pick, "from_shipped": shown})
    verdict = {"kind": kind, "policy": name, "accepted": accepted, "why": why}
    atomic_write_json(it / "accept.json", {**verdict, "from_shipped": shown})
    scores: dict[str, Any] = {
        "iteration": k,
        "fixed": kind if accepted else None,
        "policy": name,
        "accepted": accepted,
        "sets": {},
        "from_shipped": shown,
    }
    if not accepted:
        scores["tried"] = kind
    atomic_write_json(it / "scores.json", scores)
