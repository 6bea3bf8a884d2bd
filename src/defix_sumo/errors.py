"""The errors a user can cause with bad input; the CLI prints them without a traceback."""

from __future__ import annotations

from defix_sumo.config import ConfigError
from defix_sumo.resources import ResourceError
from defix_sumo.sim.network import NetworkError
from defix_sumo.sim.scenario_file import ScenarioError


def _optional_errors() -> tuple[type[Exception], ...]:
    found: list[type[Exception]] = []
    try:
        from defix_sumo.agents.checkpoint import CheckpointError

        found.append(CheckpointError)
    except ImportError:
        pass
    try:
        from defix_sumo.record.reader import LogReadError

        found.append(LogReadError)
    except ImportError:
        pass
    return tuple(found)


USER_ERRORS: tuple[type[Exception], ...] = (
    ScenarioError,
    NetworkError,
    ResourceError,
    ConfigError,
    *_optional_errors(),
)
