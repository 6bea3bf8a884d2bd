"""Offline authoring of the bundled town network and its route sets.

Nothing here runs during simulation: these tools write the files under ``networks/`` and
``routes/`` that are committed, and tests check that rebuilding them reproduces the commit.

Owns: :mod:`.town` (the bundled network, built by ``netgenerate`` and ``netconvert``) and
:mod:`.route_sets` (the ``train``, ``short`` and ``long`` sets, each kind placed at the sites its
registry entry finds).

May import: ``sim`` (the scenario kinds, their sites and the scenario reader) and the
foundation modules. Never ``runtime`` or above (``tests/test_layers.py``).
"""
