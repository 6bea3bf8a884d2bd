"""Reference drivers that need no training: the rows every table carries beside the autopilot.

* :class:`CruiseAgent` — the autopilot's PID controllers with the brake never applied. It shows
  what the brake decision is worth: with contact physics it stops at the first obstacle it hits
  and stays there (``agent_blocked``), so its RC is the autopilot's or less, and it pays for
  every car, walker and red light on the way.
* :class:`SumoAgent` — SUMO's own car-following, lane-changing and junction models drive the
  ego as an ordinary SUMO vehicle on its route (what a SUMO user gets for free), capped at the
  cruise speed and scored by the same monitor. It changes lanes by itself: past a stuck car it
  takes a free lane of its direction, or on a one-lane street overtakes through the opposite
  lane (the town records opposite lanes, so LC2013 may), which the monitor scores as driving
  outside the route lanes.
"""

from __future__ import annotations

from typing import Any

from defix_sumo.agents.base import Decision

_DRIVE = Decision(brake=False, lane_shift=0, policy="cruise")


class CruiseAgent:
    """Never brakes; steering and throttle from the shared controllers."""

    name = "cruise"
    privileged = False
    needs_raster = False

    def reset(self) -> None:
        """Nothing to forget."""

    def decide(self, inputs: Any) -> Decision:
        """Drive on, whatever is ahead."""
        return _DRIVE


class SumoAgent:
    """SUMO drives the ego (the episode reads its pose back); decisions are only logged."""

    name = "sumo"
    privileged = False
    needs_raster = False
    drives_in_sumo = True
    """Tells the episode to hand the ego to SUMO (``Episode(sumo_drives_ego=True)``)."""

    def reset(self) -> None:
        """Nothing to forget."""

    def decide(self, inputs: Any) -> Decision:
        """A placeholder decision for the log: SUMO's models act."""
        return Decision(brake=False, lane_shift=0, policy="sumo")
