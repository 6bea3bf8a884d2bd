"""docs/configuration.md documents every key of the episode config, with its current default."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

from defix_sumo.config import ConfigError, from_dict
from defix_sumo.runtime.episode import EpisodeConfig

DOC = Path(__file__).resolve().parents[1] / "docs" / "configuration.md"


def _leaf_keys(obj: object, prefix: str = "") -> dict[str, object]:
    out: dict[str, object] = {}
    for f in dataclasses.fields(obj):  # type: ignore[arg-type]
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            out.update(_leaf_keys(value, f"{prefix}{f.name}."))
        else:
            out[f"{prefix}{f.name}"] = value
    return out


def test_every_episode_config_key_is_documented_with_its_default() -> None:
    rows = {}
    for line in DOC.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[0].startswith("`"):
            names = re.findall(r"`([^`]+)`", cells[0])
            section = names[0].rsplit(".", 1)[0] + "." if "." in names[0] else ""
            defaults = [d.strip() for d in cells[1].split(",")]
            for i, name in enumerate(names):
                key = name if "." in name or not section else section + name
                rows[key] = defaults[i] if len(defaults) == len(names) else cells[1]
    for key, value in _leaf_keys(EpisodeConfig()).items():
        assert key in rows, f"docs/configuration.md does not document {key}"
        expected = _as_yaml(value)
        assert rows[key] == expected, f"{key}: documented {rows[key]}, default {expected}"


def _as_yaml(value: object) -> str:
    """A default as the doc's table writes it (YAML scalars, flow lists)."""
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_as_yaml(v) for v in value) + "]"
    if value is None:
        return "null"
    if isinstance(value, bool):
        return str(value).lower()
    return str(value)


def test_the_documented_example_is_a_valid_episode_config() -> None:
    import yaml

    block = DOC.read_text().split("```yaml\n", 1)[1].split("```", 1)[0]
    cfg = from_dict(EpisodeConfig, yaml.safe_load(block), "example")
    assert cfg.traffic.vehicles == 120 and cfg.degradation == ("jitter", "dropout")
    try:
        from_dict(EpisodeConfig, {"traffic": {"vehicels": 1}}, "typo.yaml")
    except ConfigError as exc:
        assert "typo.yaml.traffic" in str(exc) and "vehicels" in str(exc)
    else:  # pragma: no cover - the assertion is the test
        raise AssertionError("an unknown key was accepted")
