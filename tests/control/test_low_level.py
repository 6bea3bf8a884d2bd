import math

import numpy as np
import pytest

from defix_sumo.agents.base import Decision
from defix_sumo.control.low_level import ControlConfig, LowLevelController, angle_to_deg
from defix_sumo.control.planner import RoutePlanner
from defix_sumo.sim.state import EgoState


def _ego(x=0.0, y=0.0, yaw=0.0, speed=0.0):
    return EgoState(x=x, y=y, yaw=yaw, speed=speed, length=4.8, width=1.9, lane_id="", edge_id="")


def test_angle_sign():
    assert angle_to_deg(0, 0, 0, np.array([1.0, 1.0])) == pytest.approx(45.0)
    assert angle_to_deg(0, 0, math.pi / 2, np.array([1.0, 1.0])) == pytest.approx(-45.0)


def test_steers_left_toward_left_target_and_throttle_clip():
    # Straight route 2 m to the left of the ego.
    pl = RoutePlanner(np.array([[0.0, 2.0], [100.0, 2.0]]))
    ctl = LowLevelController()
    for _ in range(50):
        c = ctl.control(Decision(brake=False), _ego(), pl)
        assert 0.0 <= c.throttle <= 0.75
        assert c.brake == 0.0
    assert c.steer > 0.0
    assert c.throttle == pytest.approx(0.75)
    assert ctl.target_speed_mps == pytest.approx(4.0)  # near target > 5° off


def test_cruise_speed_on_straight():
    pl = RoutePlanner(np.array([[0.0, 0.0], [100.0, 0.0]]))
    ctl = LowLevelController(ControlConfig(cruise_speed_mps=9.0))
    c = ctl.control(Decision(False), _ego(speed=9.5), pl)
    assert ctl.target_speed_mps == 9.0
    assert c.throttle == 0.0 and c.brake == 0.0 and c.steer == pytest.approx(0.0)


def test_brake_zero_throttle_half_steer():
    route = np.array([[0.0, 2.0], [100.0, 2.0]])
    a, b = LowLevelController(), LowLevelController()
    ca = a.control(Decision(False), _ego(speed=3.0), RoutePlanner(route))
    cb = b.control(Decision(True), _ego(speed=3.0), RoutePlanner(route))
    assert cb.throttle == 0.0 and cb.brake == 1.0
    assert cb.steer == pytest.approx(0.5 * ca.steer)
    assert b.target_speed_mps == 0.0


def test_lane_shift_moves_target():
    pl = RoutePlanner(np.array([[0.0, 0.0], [100.0, 0.0]]))
    ctl = LowLevelController()
    c = ctl.control(Decision(False, lane_shift=-1), _ego(), pl)
    assert ctl.target_xy[1] == pytest.approx(-3.5)
    assert c.steer < 0.0


def test_overspeed_brake_option():
    pl = RoutePlanner(np.array([[0.0, 0.0], [100.0, 0.0]]))
    off = LowLevelController().control(Decision(False), _ego(speed=12.0), pl)
    assert off.brake == 0.0
    on = LowLevelController(ControlConfig(overspeed_brake_margin_mps=1.0))
    c = on.control(Decision(False), _ego(speed=12.0), pl)
    assert c.brake == pytest.approx(1.0) and c.throttle == 0.0
