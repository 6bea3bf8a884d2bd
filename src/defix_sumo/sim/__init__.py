"""The simulated world: the only package that talks to SUMO, and the scenario format it plays.

Owns: :mod:`.world` (libsumo: start, place the ego, read the privileged state), :mod:`.state`
(the frozen-by-convention data every layer above sees), :mod:`.network` (the sumolib view of a
network), the scenario format (:mod:`.scenario_xml` → :mod:`.scenario_model` →
:mod:`.surroundings_file`, :mod:`.mini_scenario` → :mod:`.scenario_file`; its kinds in
:mod:`.scenario_kinds`), :mod:`.director` (the adversaries, one class per kind),
:mod:`.traffic` (background vehicles and walkers), :mod:`.surroundings` (a moment's
surroundings captured and re-inserted), :mod:`.contact` (contact physics),
:mod:`.infractions` (per-step detection of the leaderboard's events) and :mod:`.reward`.

May import: ``metrics`` (the leaderboard's events and rules) and the foundation modules. Never
``sensors``, ``agents``, ``control``, ``runtime`` or anything that drives the world: they all
stand on it (``tests/test_layers.py``).
"""
