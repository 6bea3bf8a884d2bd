"""Typed run configuration: dataclasses in, YAML in and out, checked on the way in.

Every value read from a file is checked against its field's type (``camera_every_n: "ten"`` is
refused, not carried to the first step that divides by it) and, where the class declares one in
``BOUNDS``, against its range (``max_steps: -5``); unknown keys are refused. Every run saves its
resolved config beside its outputs so a number can be traced to the exact settings that produced
it.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Mapping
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


@dataclasses.dataclass(frozen=True, slots=True)
class Bound:
    """The range a numeric config value must lie in (``None``: unbounded on that side)."""

    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    """``lo`` itself is out (a rate or a length that must be positive)."""

    def holds(self, value: float) -> bool:
        """Whether ``value`` lies in the range."""
        if self.lo is not None and (value <= self.lo if self.lo_open else value < self.lo):
            return False
        return self.hi is None or value <= self.hi

    def describe(self) -> str:
        """``>= 0``, ``> 0``, ``in [0, 1]``: how an error says the range."""
        if self.lo is not None and self.hi is not None:
            return f"in {'(' if self.lo_open else '['}{self.lo:g}, {self.hi:g}]"
        if self.lo is not None:
            return f"{'>' if self.lo_open else '>='} {self.lo:g}"
        return f"<= {self.hi:g}"


AT_LEAST_0 = Bound(0)
AT_LEAST_1 = Bound(1)
POSITIVE = Bound(0, lo_open=True)
SHARE = Bound(0, 1)
"""The usual ranges: counts and distances (>= 0), sizes (>= 1), rates (> 0), shares ([0, 1])."""


def _type_name(hint: Any) -> str:
    return getattr(hint, "__name__", None) or str(hint).replace("typing.", "")


def _fits(value: Any, hint: Any) -> bool:
    """Whether a value read from YAML fits a field's annotation (nested dataclasses: a mapping)."""
    if hint is Any:
        return True
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        return any(_fits(value, a) for a in args)
    if origin is typing.Literal:
        return value in args
    if hint is type(None):
        return value is None
    if hint is bool:
        return isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if hint is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if hint is str:
        return isinstance(value, str)
    if hint is Path:
        return isinstance(value, (str, Path))
    if dataclasses.is_dataclass(hint):
        return isinstance(value, dict) or isinstance(value, hint)  # type: ignore[arg-type]
    if origin in (list, tuple) or hint in (list, tuple):
        if not isinstance(value, (list, tuple)):
            return False
        if origin is tuple and args and args[-1] is not Ellipsis:
            pairs = zip(value, args, strict=False)
            return len(value) == len(args) and all(_fits(v, a) for v, a in pairs)
        return not args or all(_fits(v, args[0]) for v in value)
    if origin in (dict, Mapping) or hint is dict:
        if not isinstance(value, dict):
            return False
        return len(args) < 2 or all(
            _fits(k, args[0]) and _fits(v, args[1]) for k, v in value.items()
        )
    return True  # a type this reader does not check (a callable, a class of the project)


def check_values(
    cls: type, data: Mapping[str, Any], where: str, hints: Mapping[str, Any] | None = None
) -> None:
    """Refuse a value of the wrong type or outside the range ``cls.BOUNDS`` gives its field.

    Raises:
        ConfigError: naming ``where.key``, what was expected and what was given.
    """
    hints = get_type_hints(cls) if hints is None else hints
    bounds: Mapping[str, Bound] = getattr(cls, "BOUNDS", {})
    for name, value in data.items():
        hint = hints.get(name, Any)
        if not _fits(value, hint):
            raise ConfigError(f"{where}.{name}: expected {_type_name(hint)}, got {value!r}")
        bound = bounds.get(name)
        if bound is None or value is None:
            continue
        numbers = value if isinstance(value, (list, tuple)) else [value]
        for number in numbers:
            if isinstance(number, (int, float)) and not bound.holds(number):
                raise ConfigError(
                    f"{where}.{name}: expected a value {bound.describe()}, got {value!r}"
                )


def from_dict(cls: type[T], data: dict[str, Any] | None, where: str = "config") -> T:
    """Build dataclass ``cls`` from a (nested) mapping, checking keys, types and ranges.

    Raises:
        ConfigError: an unknown key, a value of the wrong type, or one outside its range
            (``cls.BOUNDS``); and whatever the class's own ``validate()`` refuses.
    """
    data = dict(data or {})
    if not dataclasses.is_dataclass(cls):
        raise TypeError(f"{cls} is not a dataclass")
    hints = get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown}; expected some of {sorted(fields)}")
    check_values(cls, data, where, hints)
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
    except (TypeError, ConfigError) as exc:  # ConfigError: the class's own checks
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


def layered(base: Mapping[str, Any], *overrides: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with each override's keys on top of it, in order.

    A mapping inside a mapping is layered the same way, key by key: a file that changes one
    reward weight (``reward: {red_light: 500.0}``) keeps the others its base sets.
    """
    out = dict(base)
    for over in overrides:
        for key, value in over.items():
            below = out.get(key)
            if isinstance(value, Mapping) and isinstance(below, Mapping):
                out[key] = layered(below, value)
            else:
                out[key] = value
    return out


def with_overrides(base: T, *overrides: Mapping[str, Any], where: str = "config") -> T:
    """``base`` (a config dataclass) with ``overrides`` layered on it, checked as a file is.

    What a loop config's ``rl`` and ``classifier`` sections are to ``configs/rl.yaml`` and
    ``configs/classifier.yaml``; ``where`` names them in an error.
    """
    return from_dict(type(base), layered(to_dict(base), *overrides), where)


def load_yaml(cls: type[T], path: Path | str | None, base: T | None = None) -> T:
    """Load ``cls`` from a YAML file (``None`` = defaults).

    ``base``: the values of the keys the file leaves out (default: the dataclass's own), layered
    key by key (:func:`layered`). A file that names a few keys is then "``base`` with these
    changed", as the loop's ``rl`` section is.
    """
    if path is None:
        return base if base is not None else cls()
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: not a readable YAML file ({exc})") from exc
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    if base is not None:
        return with_overrides(base, data, where=str(path))
    return from_dict(cls, data, str(path))


def dump_yaml(obj: Any, path: Path) -> None:
    """Write a dataclass as YAML (atomically)."""
    from defix_sumo.io_utils import atomic_write_bytes

    atomic_write_bytes(Path(path), yaml.safe_dump(to_dict(obj), sort_keys=False).encode())
