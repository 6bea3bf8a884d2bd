import numpy as np
import pytest

from defix_sumo.agents.base import Decision
from defix_sumo.control import ControlConfig, KinematicBicycle, LowLevelController, RoutePlanner
from defix_sumo.sim.state import EgoState


def _l_route(radius):
    straight = [(x, 0.0) for x in np.arange(0.0, 60.0 - radius, 1.0)]
    th = np.linspace(-np.pi / 2, 0.0, 30)
    arc = [(60.0 - radius + radius * np.cos(t), radius + radius * np.sin(t)) for t in th]
    up = [(60.0, y) for y in np.arange(radius, 80.0, 1.0)]
    return np.array(straight + arc + up)


def _drive(route, config, steps=1200, dt=0.05):
    pl = RoutePlanner(route)
    ctl = LowLevelController(config)
    car = KinematicBicycle()
    x, y, yaw, v = 0.0, 0.0, 0.0, 0.0
    max_lat, max_v = 0.0, 0.0
    for _ in range(steps):
        ego = EgoState(x, y, yaw, v, 4.8, 1.9, "", "")
        c = ctl.control(Decision(False), ego, pl)
        assert 0.0 <= c.throttle <= 0.75 and -1.0 <= c.steer <= 1.0
        x, y, yaw, v = car.step(x, y, yaw, v, c.steer, c.throttle, c.brake, dt)
        pl.update(x, y)
        max_lat = max(max_lat, abs(pl.lateral_error_m))
        max_v = max(max_v, v)
        if pl.remaining_m < 1.0:
            break
    return pl, max_lat, max_v


@pytest.mark.parametrize("radius", [6.0, 10.0])
@pytest.mark.parametrize("cruise", [7.0, 10.0])
def test_follows_l_route(radius, cruise):
    pl, max_lat, max_v = _drive(_l_route(radius), ControlConfig(cruise_speed_mps=cruise))
    assert pl.remaining_m < 1.0
    assert max_lat < 1.0
    assert max_v < cruise + 0.3


def test_lane_shift_closed_loop_reaches_left_lane():
    pl = RoutePlanner(np.array([[0.0, 0.0], [200.0, 0.0]]))
    ctl = LowLevelController()
    car = KinematicBicycle()
    x, y, yaw, v = 0.0, 0.0, 0.0, 6.0
    for _ in range(200):  # 10 s
        c = ctl.control(Decision(False, lane_shift=1), EgoState(x, y, yaw, v, 4.8, 1.9, "", ""), pl)
        x, y, yaw, v = car.step(x, y, yaw, v, c.steer, c.throttle, c.brake, 0.05)
    assert y == pytest.approx(3.5, abs=0.5)
    assert abs(yaw) < 0.1
