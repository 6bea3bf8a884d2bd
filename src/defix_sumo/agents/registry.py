"""Agents by name, so stages and the CLI build them from a picklable :class:`AgentSpec`."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from defix_sumo.agents.base import Agent
from defix_sumo.errors import AgentError


@dataclass(frozen=True, slots=True)
class AgentSpec:
    """How to build an agent inside a worker process."""

    kind: str
    checkpoint: str | None = None
    options: tuple[tuple[str, object], ...] = ()


def _autopilot(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.autopilot import Autopilot

    return Autopilot()


def _cruise(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.baselines import CruiseAgent

    return CruiseAgent()


def _sumo(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.baselines import SumoAgent

    return SumoAgent()


def _overtaker(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.overtaker import Overtaker

    return Overtaker()


def _il(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.il_agent import ILAgent
    from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig

    if not spec.checkpoint:
        raise AgentError("--agent il needs --checkpoint CKPT")
    # the checkpoint must fit the sensor the episode renders (checked at load, not mid-route)
    options: dict[str, Any] = {
        "raster_channels": CHANNELS,
        "raster_shape": RasterConfig().shape,
        **dict(spec.options),
    }
    return ILAgent(Path(spec.checkpoint), **options)


def _rl(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.dqn import RLAgent

    options = dict(spec.options)
    library, policy = options.pop("library", None), options.pop("policy", None)
    if spec.checkpoint:
        return RLAgent(Path(spec.checkpoint), name=str(policy or Path(spec.checkpoint).stem))
    if not (library and policy):
        raise AgentError("--agent rl needs --library LIB_DIR --policy NAME (or --checkpoint)")
    from defix_sumo.agents.policy_library import PolicyLibrary

    lib = PolicyLibrary(str(library))
    kind = lib.get(str(policy)).scenario_kind
    return RLAgent(lib.checkpoint(str(policy)), name=str(policy), kind=kind)


def _defix(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.defix_agent import defix_from_library

    options = dict(spec.options)
    library = options.get("library")
    if not library:
        raise AgentError("--agent defix needs --library LIB_DIR (with LIB_DIR/classifier/best.pt)")
    from defix_sumo.agents.switching import SwitchConfig

    switch_options = {
        key: int(str(options[key]))
        for key in ("vote_every", "standstill_limit_steps")
        if options.get(key) is not None
    }
    return defix_from_library(
        str(library),
        il_checkpoint=spec.checkpoint,
        classifier_checkpoint=str(options["classifier"]) if options.get("classifier") else None,
        switch=SwitchConfig(**switch_options) if switch_options else None,
    )


AGENTS: dict[str, Callable[[AgentSpec], Agent]] = {
    "autopilot": _autopilot,
    "cruise": _cruise,
    "sumo": _sumo,
    "overtaker": _overtaker,
    "il": _il,
    "rl": _rl,
    "defix": _defix,
}
"""Agent kind → factory."""


def check_spec(spec: AgentSpec) -> None:
    """Refuse a spec no worker could build, before any directory or simulation is started.

    Raises:
        AgentError: an unknown kind, or a kind without the option it needs.
        CheckpointError: a checkpoint, library or classifier path that is not there.
    """
    from defix_sumo.errors import CheckpointError

    if spec.kind not in AGENTS:
        raise AgentError(
            f"--agent {spec.kind!r}: not an agent; expected one of {', '.join(sorted(AGENTS))}"
        )
    options = dict(spec.options)
    if spec.kind == "il" and not spec.checkpoint:
        raise AgentError("--agent il needs --checkpoint CKPT")
    if (
        spec.kind == "rl"
        and not spec.checkpoint
        and not (options.get("library") and options.get("policy"))
    ):
        raise AgentError("--agent rl needs --library LIB_DIR --policy NAME (or --checkpoint)")
    if spec.kind == "defix" and not options.get("library"):
        raise AgentError("--agent defix needs --library LIB_DIR (with LIB_DIR/classifier/best.pt)")
    for what, path, want in (
        ("--checkpoint", spec.checkpoint, Path.is_file),
        ("--library", options.get("library"), Path.is_dir),
        ("--classifier", options.get("classifier"), Path.is_file),
    ):
        if path and not want(Path(str(path))):
            kind = "file" if want is Path.is_file else "directory"
            raise CheckpointError(f"{what} {path}: no such {kind}")


def build_agent(spec: AgentSpec) -> Agent:
    """Instantiate the agent a spec describes (:func:`check_spec` says why one cannot be)."""
    check_spec(spec)
    return AGENTS[spec.kind](spec)
