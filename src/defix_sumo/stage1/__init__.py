"""Stage 1 of DeFIX: the privileged autopilot's dataset, the IL brake classifier and DAgger.

Owns: :mod:`.collect` (drive routes with an expert, keep raster + speed history + brake
labels), :mod:`.train_il` (the 704-feature brake net), :mod:`.dagger` (the IL agent drives,
the autopilot labels, the parts aggregate) and :mod:`.run` (``stage1``: the rounds, their
closed-loop evaluation, Table I and the round chosen on validation routes).

May import: ``runtime``, ``control``, ``agents``, ``data``, ``record``, ``sensors``, ``sim``,
``metrics`` and the foundation modules. Never ``envs``, ``stage2``, ``replay`` or ``cli``
(``tests/test_layers.py``).
"""
