"""Offline authoring of the bundled town network and its route sets.

Nothing here runs during simulation: these tools write the files under ``networks/`` and
``routes/`` that are committed, and tests check that rebuilding them reproduces the commit.
"""
