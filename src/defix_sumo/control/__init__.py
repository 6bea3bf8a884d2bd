"""control layer of defix_sumo: the PID controllers, route planner and ego vehicle model.

Every agent only decides *whether to brake* and *which lane to aim for*; these shared pieces turn
that into steer/throttle/brake, so agents differ only in their decisions (as in the paper).

Owns: :mod:`.planner` (4 m waypoints, progress, ±3.5 m shifts), :mod:`.pid`,
:mod:`.low_level` (a ``Decision`` → steer/throttle/brake, the authors' gains) and
:mod:`.vehicle_model` (the kinematic bicycle).

May import: ``agents`` (the ``Decision`` and ``Control`` it executes), ``sim`` and the
foundation modules. Never ``runtime`` or above (``tests/test_layers.py``).
"""

from defix_sumo.control.low_level import ControlConfig, LowLevelController, angle_to_deg
from defix_sumo.control.pid import PIDController
from defix_sumo.control.planner import LANE_WIDTH_M, RoutePlanner, to_ego_frame
from defix_sumo.control.vehicle_model import KinematicBicycle

__all__ = [
    "LANE_WIDTH_M",
    "ControlConfig",
    "KinematicBicycle",
    "LowLevelController",
    "PIDController",
    "RoutePlanner",
    "angle_to_deg",
    "to_ego_frame",
]
