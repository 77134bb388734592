"""The support polygon: its convex hull, projection onto it, and shrinking it."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

from robot.control.wholebody.support_polygon import convex_hull, project_into, shrink

_coordinate = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False, allow_subnormal=False)
_points = st.lists(st.tuples(_coordinate, _coordinate), min_size=3, max_size=30).map(
    lambda points: np.array(points, dtype=float)
)
# one foot, sole frame at the origin: 0.24 m long, 0.10 m wide
_SOLE = np.array([[0.15, 0.05], [-0.09, 0.05], [-0.09, -0.05], [0.15, -0.05]])


def _edge_crosses(hull: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Per point and edge: positive left of the edge (inside a CCW polygon)."""
    start, end = hull, np.roll(hull, -1, axis=0)
    edge = end - start
    relative = points[:, np.newaxis, :] - start[np.newaxis, :, :]
    return edge[:, 0] * relative[..., 1] - edge[:, 1] * relative[..., 0]


def _area(hull: np.ndarray) -> float:
    x, y = hull[:, 0], hull[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _boundary_distance(hull: np.ndarray, point: np.ndarray) -> float:
    # brute force: densely sampled edges
    t = np.linspace(0.0, 1.0, 4001)[:, np.newaxis]
    samples = np.vstack([a + t * (b - a) for a, b in zip(hull, np.roll(hull, -1, axis=0))])
    return float(np.min(np.linalg.norm(samples - point, axis=1)))


@settings(max_examples=200, deadline=None)
@given(_points)
def test_every_point_lies_inside_or_on_its_hull(points: np.ndarray) -> None:
    hull = convex_hull(points)
    assume(len(hull) >= 3)
    assert np.all(_edge_crosses(hull, points) >= -1e-8)


@settings(max_examples=200, deadline=None)
@given(_points)
def test_hull_vertices_turn_left_at_every_corner(points: np.ndarray) -> None:
    hull = convex_hull(points)
    assume(len(hull) >= 3)
    previous, following = np.roll(hull, 1, axis=0), np.roll(hull, -1, axis=0)
    a, b = hull - previous, following - hull
    turns = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    assert np.all(turns > 0.0)
    assert _area(hull) > 0.0


@settings(max_examples=200, deadline=None)
@given(_points)
def test_the_hull_has_the_area_qhull_finds(points: np.ndarray) -> None:
    hull = convex_hull(points)
    try:
        reference = ConvexHull(points)
    except Exception:  # noqa: BLE001 - qhull refuses flat point sets; nothing to compare
        assume(False)
    assume(reference.volume > 1e-6)
    assert _area(hull) == pytest.approx(reference.volume, rel=1e-6, abs=1e-8)


def test_the_hull_of_two_feet_drops_the_inner_corners() -> None:
    left, right = _SOLE + [0.0, 0.09], _SOLE + [0.0, -0.09]
    hull = convex_hull(np.vstack([left, right]))
    expected = {(0.15, 0.14), (-0.09, 0.14), (-0.09, -0.14), (0.15, -0.14)}
    assert {tuple(np.round(v, 9)) for v in hull} == expected


def test_duplicate_and_collinear_points_leave_fewer_than_three_vertices() -> None:
    assert len(convex_hull(np.array([[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]))) == 1
    assert len(convex_hull(np.array([[0.0, 0.0], [1.0, 1.0], [0.5, 0.5]]))) == 2


@settings(max_examples=200, deadline=None)
@given(_points, st.data())
def test_points_inside_the_hull_are_left_where_they_are(
    points: np.ndarray, data: st.DataObject
) -> None:
    hull = convex_hull(points)
    # slivers put every interior point within rounding of an edge
    assume(len(hull) >= 3 and _area(hull) > 1e-6)
    weights = np.array(
        data.draw(st.lists(st.floats(0.01, 1.0), min_size=len(hull), max_size=len(hull)))
    )
    inside = (weights / weights.sum()) @ hull
    np.testing.assert_allclose(project_into(hull, inside), inside, rtol=0.0, atol=1e-15)


@settings(max_examples=100, deadline=None)
@given(_points, st.tuples(st.floats(-3.0, 3.0), st.floats(-3.0, 3.0)))
def test_points_outside_go_to_the_nearest_point_of_the_boundary(
    points: np.ndarray, target: tuple[float, float]
) -> None:
    hull = convex_hull(points)
    assume(len(hull) >= 3 and _area(hull) > 1e-4)
    point = np.array(target)
    assume(np.min(_edge_crosses(hull, point[np.newaxis])) < -1e-6)
    projected = project_into(hull, point)
    distance = float(np.linalg.norm(projected - point))
    # on the boundary, and no sampled boundary point is nearer (up to the sampling step)
    assert _boundary_distance(hull, projected) < 1e-3
    assert distance <= _boundary_distance(hull, point) + 1e-12
    assert distance >= _boundary_distance(hull, point) - 1e-3


def test_a_point_beside_a_foot_goes_to_the_nearest_edge_or_corner() -> None:
    hull = convex_hull(_SOLE)
    np.testing.assert_allclose(project_into(hull, np.array([0.0, 0.2])), [0.0, 0.05])
    np.testing.assert_allclose(project_into(hull, np.array([0.3, -0.3])), [0.15, -0.05])
    np.testing.assert_allclose(project_into(hull, np.array([-0.5, 0.01])), [-0.09, 0.01])


def test_a_degenerate_hull_projects_to_its_mean_and_an_empty_one_not_at_all() -> None:
    segment = np.array([[0.0, 0.0], [1.0, 0.0]])
    np.testing.assert_allclose(project_into(segment, np.array([3.0, 3.0])), [0.5, 0.0])
    np.testing.assert_allclose(project_into(np.zeros((0, 2)), np.array([3.0, 3.0])), [3.0, 3.0])


def test_shrink_moves_every_edge_of_a_sole_the_margin_inwards() -> None:
    hull = convex_hull(_SOLE)
    shrunk = shrink(hull, 0.01)
    lower, upper = hull.min(axis=0), hull.max(axis=0)
    np.testing.assert_allclose(shrunk.min(axis=0), lower + 0.01, atol=1e-12)
    np.testing.assert_allclose(shrunk.max(axis=0), upper - 0.01, atol=1e-12)
    assert np.all(_edge_crosses(hull, shrunk) > 0.0)


def test_a_hull_too_small_for_the_margin_shrinks_to_its_centroid() -> None:
    hull = convex_hull(_SOLE)
    np.testing.assert_allclose(shrink(hull, 1.0), hull.mean(axis=0, keepdims=True))


def test_shrink_by_zero_changes_nothing() -> None:
    hull = convex_hull(_SOLE)
    np.testing.assert_array_equal(shrink(hull, 0.0), hull)


def test_a_shrunk_sole_keeps_the_margin_from_every_edge() -> None:
    hull = convex_hull(_SOLE)
    shrunk = shrink(hull, 0.01)
    edge_lengths = np.linalg.norm(np.roll(hull, -1, axis=0) - hull, axis=1)
    distances = _edge_crosses(hull, shrunk) / edge_lengths
    assert np.all(distances >= 0.01 - 1e-9)
