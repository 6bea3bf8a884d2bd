"""Gymnasium environments (``import defix_sumo.envs`` registers them).

``gymnasium.make("defix_sumo/MiniScenario-v0", scenarios=DIR_OR_FILE)`` and
``gymnasium.make("defix_sumo/Route-v0", routes="short")``; see :mod:`defix_sumo.envs.driving`.
Without the import, ``gymnasium.make("defix_sumo.envs:defix_sumo/MiniScenario-v0")`` imports it.

Owns: :mod:`.driving` (``MiniScenarioEnv``, ``RouteEnv`` and their ``EnvConfig``).

May import: ``runtime`` (the episode they step), ``agents``, ``sensors``, ``sim`` and the
foundation modules. Never ``stage1``, ``stage2``, ``replay`` or ``cli`` (``tests/test_layers.py``).
"""

from gymnasium.envs.registration import register, registry

ENV_IDS = ("defix_sumo/MiniScenario-v0", "defix_sumo/Route-v0")

for _id, _entry in zip(
    ENV_IDS,
    ("defix_sumo.envs.driving:MiniScenarioEnv", "defix_sumo.envs.driving:RouteEnv"),
    strict=True,
):
    if _id not in registry:
        register(id=_id, entry_point=_entry)
