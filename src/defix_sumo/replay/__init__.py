"""Reading back what an episode logged: MCAP replay inspection.

Owns: :mod:`.load` (an episode's MCAP log → ego samples, actors, policy segments, a summary),
:mod:`.render` (bird's-eye frames, PNG/MP4 of a log) and :mod:`.export` (a log → Foxglove-ready
MCAP with the network drawn, or a mini-scenario's starting point).

May import: ``record``, ``sim``, ``sensors``, ``authoring`` and the foundation modules. Never
``runtime``, ``stage1``, ``stage2`` or ``cli`` (``tests/test_layers.py``).
"""
