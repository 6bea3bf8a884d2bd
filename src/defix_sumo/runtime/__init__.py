"""Driving one agent over routes and mini-scenarios: the shared stepping episode and where it runs.

Owns: :mod:`.episode` (one route or mini, step by step, with its MCAP log and leaderboard
score), :mod:`.evaluate` (a route set × seeds → ``summary.json``), :mod:`.workers` and the
backends it picks from (:mod:`.backend`, :mod:`.process_backend`, :mod:`.ray_backend`: one
libsumo simulation per process), :mod:`.step_timer` (wall time per pipeline step) and
:mod:`.state_sampler` (a drive's states kept for the policy classifier).

May import: the world and its drivers (``sim``, ``control``, ``sensors``, ``record``,
``metrics``, ``agents``) and the foundation modules. Never ``envs``, ``stage1``, ``stage2``,
``replay`` or ``cli``: those are built on top of it (``tests/test_layers.py``).
"""
