"""Every config class refuses, on load, a value of the wrong type, one out of range and an
unknown key, each with one message naming the key (``docs/configuration.md``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from defix_sumo.agents.autopilot import AutopilotConfig
from defix_sumo.agents.overtaker import OvertakerConfig
from defix_sumo.agents.switching import SwitchConfig
from defix_sumo.config import ConfigError, from_dict
from defix_sumo.control.low_level import ControlConfig
from defix_sumo.envs.driving import EnvConfig
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.sensors.raster_config import RasterConfig
from defix_sumo.sim.reward import RewardWeights
from defix_sumo.sim.traffic import TrafficConfig
from defix_sumo.sim.world import WorldConfig
from defix_sumo.stage1.run import Stage1Config
from defix_sumo.stage1.train_il import TrainILConfig
from defix_sumo.stage2.loop import LoopConfig
from defix_sumo.stage2.rl_config import TrainRLConfig
from defix_sumo.stage2.train_classifier import TrainClassifierConfig

CASES: list[tuple[type, dict[str, Any], dict[str, Any], str]] = [
    # class, a wrong type, a value out of range, the key both name
    (EpisodeConfig, {"camera_every_n": "ten"}, {"max_steps": -5}, "max_steps"),
    (WorldConfig, {"step_length_s": "fast"}, {"step_length_s": 0.0}, "step_length_s"),
    (TrafficConfig, {"vehicles": "many"}, {"vehicles": -1}, "vehicles"),
    (RewardWeights, {"collision": "a lot"}, {"collision": -1500.0}, "collision"),
    (ControlConfig, {"steer_kp": [1]}, {"max_throttle": 2.0}, "max_throttle"),
    (EnvConfig, {"decision_period": 2.5}, {"approach_share": 1.5}, "approach_share"),
    (SwitchConfig, {"vote_every": "5"}, {"vote_every": 0}, "vote_every"),
    (AutopilotConfig, {"ego_ray_m": "far"}, {"ego_ray_m": -1.0}, "ego_ray_m"),
    (OvertakerConfig, {"wait_s": None}, {"give_up_s": 0.0}, "give_up_s"),
    (RasterConfig, {"size_px": 128.0}, {"ego_row_frac": 1.2}, "ego_row_frac"),
    (TrainRLConfig, {"frames": "30k"}, {"lr": 0.0}, "lr"),
    (TrainClassifierConfig, {"epochs": True}, {"lr": -1e-3}, "lr"),
    (LoopConfig, {"iterations": "two"}, {"workers": 0}, "workers"),
    (Stage1Config, {"dagger_rounds": "2"}, {"workers": 0}, "workers"),
    (TrainILConfig, {"lr": "1e-3"}, {"batch_size": 0}, "batch_size"),
]


def _load(cls: type, data: dict[str, Any]) -> object:
    return cls.from_dict(data) if cls is TrainILConfig else from_dict(cls, data)


@pytest.mark.parametrize(("cls", "wrong", "out", "key"), CASES, ids=[c[0].__name__ for c in CASES])
def test_a_config_refuses_a_wrong_type_a_value_out_of_range_and_an_unknown_key(
    cls: type, wrong: dict[str, Any], out: dict[str, Any], key: str
) -> None:
    (name,) = wrong
    with pytest.raises(ConfigError, match=rf"{name}: expected .*, got "):
        _load(cls, wrong)
    with pytest.raises(ConfigError, match=rf"{key}: expected a value (>=? |in ).*, got "):
        _load(cls, out)
    with pytest.raises(ConfigError, match="unknown .*bogus"):
        _load(cls, {"bogus": 1})
    _load(cls, {})  # the defaults pass their own checks


def test_nested_sections_name_their_path() -> None:
    with pytest.raises(ConfigError, match=r"config\.traffic\.vehicles: expected int, got 'many'"):
        from_dict(EpisodeConfig, {"traffic": {"vehicles": "many"}})
    with pytest.raises(ConfigError, match=r"config\.episode\.max_steps: expected a value >= 1"):
        from_dict(LoopConfig, {"episode": {"max_steps": 0}})


def test_an_int_is_a_float_but_a_bool_is_not_an_int() -> None:
    assert from_dict(TrafficConfig, {"warmup_s": 20}).warmup_s == 20
    with pytest.raises(ConfigError, match="vehicles: expected int, got True"):
        from_dict(TrafficConfig, {"vehicles": True})


def test_a_train_rl_config_of_a_few_keys_changes_only_those_of_the_shipped_one(
    tmp_path: Path,
) -> None:
    """``train-rl --config`` layers a file over ``configs/rl.yaml``, as the loop's ``rl`` does."""
    import dataclasses

    shipped = TrainRLConfig.default()
    assert shipped != TrainRLConfig()  # the dataclass's own defaults are not the recipe
    few = tmp_path / "few.yaml"
    few.write_text("frames: 60000\nreward: {xi_covers_stuck_queue: true}\n")
    loaded = TrainRLConfig.load(few)
    changed = {f.name for f in dataclasses.fields(shipped)}
    changed = {n for n in changed if getattr(loaded, n) != getattr(shipped, n)}
    assert changed == {"frames", "reward"} and loaded.frames == 60000
    assert TrainRLConfig.load(None) == shipped
    few.write_text("reward: {xi_covers_stuck_queue: 1}\n")
    with pytest.raises(ConfigError, match=r"reward\.xi_covers_stuck_queue: expected bool"):
        TrainRLConfig.load(few)


def test_one_reward_weight_changed_keeps_the_others_below_it(tmp_path: Path) -> None:
    """``reward`` is layered key by key: ``rl_by_kind`` over ``rl``, a file over its base."""
    from defix_sumo.config import load_yaml, with_overrides
    from defix_sumo.stage2.loop import rl_config_for

    loop = LoopConfig(
        rl={"reward": {"xi_covers_stuck_queue": True}},
        rl_by_kind={"static_obstacle": {"reward": {"red_light": 500.0}}},
    )
    both = {"xi_covers_stuck_queue": True, "red_light": 500.0}
    assert rl_config_for(loop, "static_obstacle").reward == both
    assert rl_config_for(loop, "stuck_vehicle").reward == {"xi_covers_stuck_queue": True}
    one = tmp_path / "one.yaml"
    one.write_text("reward: {red_light: 500.0}\n")
    base = with_overrides(TrainRLConfig.default(), {"reward": {"xi_covers_stuck_queue": True}})
    assert load_yaml(TrainRLConfig, one, base=base).reward == both


def test_a_loop_config_with_a_bad_rl_or_classifier_key_is_refused_on_load(
    tmp_path: Path,
) -> None:
    """Named by file and section when the config loads, not when iteration 0 trains."""
    path = tmp_path / "loop.yaml"
    for section, message in (
        ("rl: {frame: 100}", r"loop\.yaml: rl: unknown key\(s\) \['frame'\]"),
        ("rl: {reward: {xi_covers_stuck_queue: 1}}", r"loop\.yaml: rl: reward\.xi_covers"),
        ("classifier: {epochs: many}", r"loop\.yaml: classifier\.epochs: expected int"),
        (
            "rl_by_kind: {jaywalker: {grid_channels: [walkers]}}",
            r"loop\.yaml: rl \+ rl_by_kind\.jaywalker: grid_channels",
        ),
    ):
        path.write_text(section + "\n")
        with pytest.raises(ConfigError, match=message):
            LoopConfig.load(path)
