"""Agents by name, so stages and the CLI build them from a picklable :class:`AgentSpec`."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from defix_sumo.agents.base import Agent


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
        raise ValueError("--agent il needs --checkpoint CKPT")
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
        raise ValueError("--agent rl needs --library LIB_DIR --policy NAME (or --checkpoint)")
    from defix_sumo.agents.policy_library import PolicyLibrary

    path = PolicyLibrary(str(library)).checkpoint(str(policy))
    return RLAgent(path, name=str(policy))


def _defix(spec: AgentSpec) -> Agent:
    from defix_sumo.agents.defix_agent import defix_from_library

    options = dict(spec.options)
    library = options.get("library")
    if not library:
        raise ValueError("--agent defix needs --library LIB_DIR (with LIB_DIR/classifier/best.pt)")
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


def build_agent(spec: AgentSpec) -> Agent:
    """Instantiate the agent a spec describes."""
    try:
        factory = AGENTS[spec.kind]
    except KeyError as exc:
        raise ValueError(f"unknown agent {spec.kind!r}; expected one of {sorted(AGENTS)}") from exc
    return factory(spec)
