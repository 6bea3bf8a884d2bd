import math

import numpy as np
import pytest

from defix_sumo.control.planner import RoutePlanner, to_ego_frame


def _l_route():
    return np.array([[0.0, 0.0], [50.0, 0.0], [50.0, 50.0]])


def test_spacing_close_to_4m_and_arc_length():
    pl = RoutePlanner(_l_route(), spacing_m=4.0)
    step = np.diff(pl.s)
    assert np.all(step <= 4.0 + 1e-9)
    assert np.all(step > 3.5)
    assert pl.length_m == pytest.approx(100.0)
    assert pl.s[-1] == pytest.approx(100.0)
    assert pl.headings[0] == pytest.approx(0.0)
    assert pl.headings[-1] == pytest.approx(math.pi / 2)
    assert pl.waypoints.shape == (len(pl.s), 2)


def test_drops_duplicates_and_rejects_degenerate():
    pl = RoutePlanner(np.array([[0, 0], [0, 0], [10, 0]], dtype=float))
    assert pl.length_m == pytest.approx(10.0)
    with pytest.raises(ValueError):
        RoutePlanner(np.array([[1.0, 1.0], [1.0, 1.0]]))


def test_progress_is_monotonic_and_near_is_ahead():
    pl = RoutePlanner(_l_route())
    last = 0.0
    for x in np.arange(0.0, 44.0, 0.35):  # straight part (the corner is chord-cut)
        p = pl.update(x, 0.3)
        assert p >= last
        last = p
        near = pl.near_waypoint()
        ahead = near[0] - x if near[1] < 1e-6 else 50.0 - x + near[1]
        assert 4.0 - 1e-6 <= ahead <= 8.0 + 1e-6
    assert pl.lateral_error_m == pytest.approx(0.3)
    # Moving backwards never lowers progress.
    assert pl.update(10.0, 0.0) == pytest.approx(last)
    assert pl.remaining_m == pytest.approx(100.0 - last)


def test_loop_does_not_jump():
    # A route that comes back over its start: the projection must stay on the first pass.
    route = np.array([[0, 0], [40, 0], [40, 20], [0, 20], [0, 0.5], [40, 0.5]], dtype=float)
    pl = RoutePlanner(route)
    pl.update(5.0, 0.4)
    assert pl.progress_m == pytest.approx(5.0, abs=0.5)


def test_far_waypoint_and_extrapolation():
    pl = RoutePlanner(_l_route(), far_distance_m=20.0)
    # One update moves at most search_ahead_m (30 m): a jump of 40 m needs localize().
    assert pl.update(40.0, 0.0) < 40.0
    assert pl.localize(40.0, 0.0) == pytest.approx(40.0)
    np.testing.assert_allclose(pl.far_waypoint(), [50.0, 10.0], atol=1e-6)
    pl.localize(50.0, 49.0)
    near = pl.near_waypoint()
    assert near[1] > 49.0 + 3.9  # beyond the route end, still ahead


def test_shifted_left_and_right():
    p = np.array([10.0, 0.0])
    left = RoutePlanner.shifted(p, +1, ego_yaw=0.0)
    right = RoutePlanner.shifted(p, -1, ego_yaw=0.0)
    np.testing.assert_allclose(left, [10.0, 3.5])
    np.testing.assert_allclose(right, [10.0, -3.5])
    # Relative to the ego heading, not the road.
    up = RoutePlanner.shifted(p, +1, ego_yaw=math.pi / 2)
    np.testing.assert_allclose(up, [6.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(RoutePlanner.shifted(p, 0, 1.0), p)


def test_to_ego_frame():
    e = to_ego_frame(np.array([[1.0, 1.0]]), 1.0, 0.0, math.pi / 2)
    np.testing.assert_allclose(e, [[1.0, 0.0]], atol=1e-12)


def test_reset_to_progress_and_loop_localize():
    route = np.array([[0, 0], [40, 0], [40, 20], [0, 20], [0, 0.5], [40, 0.5]], dtype=float)
    pl = RoutePlanner(route)
    pl.reset(progress_m=119.5)  # second pass over the start
    pl.update(5.0, 0.4)
    assert pl.progress_m == pytest.approx(124.5, abs=0.1)
    pl.reset()
    assert pl.progress_m == 0.0
