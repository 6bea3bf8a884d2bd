"""Wall time per step of a long run, kept in a JSON file beside its outputs.

``loop`` writes ``RUN/iter_K/timings.json`` (evaluate, mine, train RL, classifier data and
training, each evaluation set) and ``RUN/timings.json`` (the baselines), and ``report`` renders
them: where an iteration's time goes is the first question before making it shorter. A step
that resumes adds its new seconds to what the interrupted run had written; a step skipped as
finished adds ~0.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from defix_sumo.io_utils import atomic_write_json, read_json


class StepTimer:
    """Accumulate ``{step: seconds}`` in ``path`` (rewritten after every step)."""

    def __init__(self, path: Path, say=None) -> None:  # noqa: ANN001 - a print-like callable
        self.path = Path(path)
        found = read_json(self.path)
        self.seconds: dict[str, float] = (
            {str(k): float(v) for k, v in found.items()} if isinstance(found, dict) else {}
        )
        self._say = say

    @contextmanager
    def step(self, name: str) -> Iterator[None]:
        """Time the block as ``name``; written even when the block raises (a partial step)."""
        t0 = time.perf_counter()
        try:
            yield
        finally:
            spent = time.perf_counter() - t0
            self.seconds[name] = round(self.seconds.get(name, 0.0) + spent, 2)
            self.path.parent.mkdir(parents=True, exist_ok=True)
            atomic_write_json(self.path, self.seconds)
            if self._say is not None and spent >= 1.0:
                self._say(f"  {name}: {spent:.0f} s")

    @property
    def total_s(self) -> float:
        """All steps' seconds together."""
        return float(sum(self.seconds.values()))
