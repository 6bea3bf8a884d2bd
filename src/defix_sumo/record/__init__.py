"""Record layer: one MCAP file per evaluated route, viewable in Foxglove, read back for Stage 2.

See :mod:`defix_sumo.record.writer` for the channels and :mod:`defix_sumo.record.reader` for
reading complete or damaged files.

Owns: :mod:`.writer`, :mod:`.reader` and :mod:`.schemas` (with the bundled Foxglove schemas).

May import: ``sim`` (the state it logs) and the foundation modules. Never ``runtime`` or
``replay``: the episode calls the writer, and replay reads what it wrote
(``tests/test_layers.py``).
"""

from defix_sumo.record.reader import EpisodeLog, LogMessage, LogReadError, iter_messages, read_log
from defix_sumo.record.schemas import FOXGLOVE_SCHEMAS_VERSION
from defix_sumo.record.writer import TOPICS, EpisodeRecorder

__all__ = [
    "FOXGLOVE_SCHEMAS_VERSION",
    "TOPICS",
    "EpisodeLog",
    "EpisodeRecorder",
    "LogMessage",
    "LogReadError",
    "iter_messages",
    "read_log",
]
