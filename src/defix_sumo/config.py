"""Typed run configuration: dataclasses in, YAML in and out, unknown keys rejected.

Every run saves its resolved config beside its outputs so a number can be traced to the exact
settings that produced it.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, TypeVar, get_type_hints

import yaml

from defix_sumo.errors import UserError

T = TypeVar("T")


class ConfigError(UserError, ValueError):
    """A config file has an unknown key or a value of the wrong type."""


REPORTED_SETS = ("short", "long")
"""The route sets results are reported on: no choice may be made on them."""


def refuse_reported_set(where: str, key: str, value: str, eval_sets: tuple[str, ...] = ()) -> None:
    """Refuse a route set results are reported on where a config trains or selects.

    Raises :class:`ConfigError` if ``value`` (the route set ``key`` names) is ``short``,
    ``long`` or one of ``eval_sets``.
    """
    if value in REPORTED_SETS or value in eval_sets:
        raise ConfigError(
            f"{where}: {key} = {value!r}: {', '.join(REPORTED_SETS)} and the evaluation sets "
            "are only ever scored, never trained on or selected on (use train-fit and val)"
        )


def from_dict(cls: type[T], data: dict[str, Any] | None, where: str = "config") -> T:
    """Build dataclass ``cls`` from a (nested) mapping; unknown keys raise :class:`ConfigError`."""
    data = dict(data or {})
    if not dataclasses.is_dataclass(cls):
        raise TypeError(f"{cls} is not a dataclass")
    hints = get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown}; expected some of {sorted(fields)}")
    kwargs: dict[str, Any] = {}
    for name, value in data.items():
        hint = hints[name]
        if dataclasses.is_dataclass(hint) and isinstance(value, dict):
            kwargs[name] = from_dict(hint, value, f"{where}.{name}")  # type: ignore[arg-type]
        elif isinstance(value, list):
            kwargs[name] = tuple(value) if "tuple" in str(hint) else value
        else:
            kwargs[name] = value
    try:
        return cls(**kwargs)
    except TypeError as exc:
        raise ConfigError(f"{where}: {exc}") from exc


def to_dict(obj: Any) -> dict[str, Any]:
    """A dataclass as a plain mapping (tuples become lists, for YAML)."""

    def clean(value: Any) -> Any:
        if isinstance(value, tuple):
            return [clean(v) for v in value]
        if isinstance(value, list):
            return [clean(v) for v in value]
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        return value

    return clean(dataclasses.asdict(obj))


def load_yaml(cls: type[T], path: Path | str | None) -> T:
    """Load ``cls`` from a YAML file (``None`` = defaults)."""
    if path is None:
        return cls()
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: not a readable YAML file ({exc})") from exc
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    return from_dict(cls, data, str(path))


def dump_yaml(obj: Any, path: Path) -> None:
    """Write a dataclass as YAML (atomically)."""
    from defix_sumo.io_utils import atomic_write_bytes

    atomic_write_bytes(Path(path), yaml.safe_dump(to_dict(obj), sort_keys=False).encode())
