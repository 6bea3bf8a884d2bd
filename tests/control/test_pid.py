import pytest

from defix_sumo.control.pid import PIDController


def test_terms_on_known_sequence():
    pid = PIDController(kp=2.0, ki=3.0, kd=5.0, window=4)
    errors = [1.0, 2.0, 4.0, -1.0, 0.5, 0.5]
    window = [0.0] * 4
    prev = 0.0
    for e in errors:
        window = window[1:] + [e]
        expected = 2.0 * e + 3.0 * sum(window) / 4 + 5.0 * (e - prev)
        prev = e
        assert pid.step(e) == pytest.approx(expected)


def test_pure_terms():
    assert PIDController(1.5, 0.0, 0.0).step(2.0) == pytest.approx(3.0)
    # Zero-filled window: the first integral is e / window.
    assert PIDController(0.0, 1.0, 0.0, window=40).step(4.0) == pytest.approx(0.1)
    d = PIDController(0.0, 0.0, 1.0)
    d.step(1.0)
    assert d.step(3.0) == pytest.approx(2.0)


def test_integral_saturates_at_window_mean():
    pid = PIDController(0.0, 1.0, 0.0, window=40)
    for _ in range(1000):
        out = pid.step(0.3)
    assert out == pytest.approx(0.3)
    assert pid.integral == pytest.approx(0.3)


def test_reset():
    pid = PIDController(1.0, 1.0, 1.0, window=5)
    first = pid.step(1.0)
    pid.step(7.0)
    pid.reset()
    assert pid.step(1.0) == pytest.approx(first)


def test_bad_window():
    with pytest.raises(ValueError):
        PIDController(1.0, 0.0, 0.0, window=0)
