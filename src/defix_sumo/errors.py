"""The errors a user can cause with bad input; the CLI prints them without a traceback."""

from __future__ import annotations

from defix_sumo.config import ConfigError
from defix_sumo.resources import ResourceError
from defix_sumo.sim.network import NetworkError
from defix_sumo.sim.scenario_file import ScenarioError


class CheckpointError(RuntimeError):
    """A checkpoint file is missing, unreadable, of the wrong kind or does not fit.

    Defined here, not in ``agents/checkpoint.py``, so the CLI can catch it without importing
    torch (which costs seconds on every verb).
    """


def _optional_errors() -> tuple[type[Exception], ...]:
    found: list[type[Exception]] = []
    try:
        from defix_sumo.record.reader import LogReadError

        found.append(LogReadError)
    except ImportError:
        pass
    return tuple(found)


USER_ERRORS: tuple[type[Exception], ...] = (
    CheckpointError,
    ScenarioError,
    NetworkError,
    ResourceError,
    ConfigError,
    *_optional_errors(),
)
