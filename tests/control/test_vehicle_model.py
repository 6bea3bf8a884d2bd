import math

import pytest

from defix_sumo.control.vehicle_model import KinematicBicycle


def test_straight_line_and_no_reverse():
    car = KinematicBicycle()
    x, y, yaw, v = 0.0, 0.0, 0.0, 5.0
    for _ in range(20):
        x, y, yaw, v = car.step(x, y, yaw, v, 0.0, 0.0, 0.0, 0.05)
    assert y == pytest.approx(0.0)
    assert yaw == pytest.approx(0.0)
    assert 4.0 < x < 5.0 and v < 5.0  # coasting slows down
    for _ in range(40):
        x, y, yaw, v = car.step(x, y, yaw, v, 0.0, 0.0, 1.0, 0.05)
    assert v == 0.0
    x2, *_ = car.step(x, y, yaw, v, 0.0, 0.0, 1.0, 0.05)
    assert x2 == pytest.approx(x)


def test_throttle_map():
    car = KinematicBicycle()
    _, _, _, v = car.step(0, 0, 0, 0.0, 0.0, 0.75, 0.0, 0.1)
    assert v == pytest.approx(0.35)


def test_positive_steer_turns_left():
    car = KinematicBicycle()
    x, y, yaw, v = 0.0, 0.0, 0.0, 5.0
    for _ in range(10):
        x, y, yaw, v = car.step(x, y, yaw, v, 0.5, 0.2, 0.0, 0.05)
    assert yaw > 0.0 and y > 0.0
    x, y, yaw, v = car.step(0.0, 0.0, 0.0, 5.0, -0.5, 0.2, 0.0, 0.05)
    assert yaw < 0.0 and y < 0.0


def test_turn_radius_matches_geometry():
    car = KinematicBicycle()
    delta = 0.3 * car.max_steer_rad
    beta = math.atan(0.5 * math.tan(delta))
    radius = 0.5 * car.wheelbase_m / math.sin(beta)
    _, _, yaw, _ = car.step(0.0, 0.0, 0.0, 4.0, 0.3, 0.0, 0.0, 0.0)
    assert yaw == 0.0
    # Hold speed with a throttle that exactly cancels drag, one second.
    yaw, x, y, v = 0.0, 0.0, 0.0, 4.0
    drag = car.rolling_drag_mps2 + car.aero_drag_per_m * 16.0
    thr = drag / car.max_accel_mps2 * 0.75
    for _ in range(100):
        x, y, yaw, v = car.step(x, y, yaw, v, 0.3, thr, 0.0, 0.01)
    assert yaw == pytest.approx(4.0 / radius, rel=1e-3)
