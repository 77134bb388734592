"""The ICP plan follows the pendulum dynamics, is continuous, and comes to rest."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.control.wholebody.capture_point_planner import CapturePointPlan, CmpSegment

OMEGA_PER_S = math.sqrt(9.81 / 0.9)


def _walking_plan(start_time_s: float = 2.0) -> CapturePointPlan:
    # transfer to the right foot, stand on it, transfer to the left, stand, settle in the middle
    right, left, middle = np.array([0.0, -0.1]), np.array([0.3, 0.1]), np.array([0.3, 0.0])
    start = np.array([0.0, 0.0])
    segments = [
        CmpSegment(0.4, start, right),
        CmpSegment(0.6, right, right),
        CmpSegment(0.2, right, left),
        CmpSegment(0.6, left, left),
        CmpSegment(0.3, left, middle),
        CmpSegment(1.0, middle, middle),
    ]
    return CapturePointPlan(start_time_s, segments, OMEGA_PER_S)


def _sample_times(plan: CapturePointPlan) -> np.ndarray:
    # inside every segment, away from the boundaries where the CMP rate jumps
    times = []
    for start_s, segment in zip(plan.segment_start_times_s, plan.segments):
        times.extend(start_s + segment.duration_s * np.array([0.1, 0.37, 0.5, 0.81, 0.95]))
    return np.array(times)


def test_the_icp_reference_obeys_the_pendulum_dynamics_in_every_segment() -> None:
    plan = _walking_plan()
    h = 1e-6
    for t in _sample_times(plan):
        reference = plan.reference(t)
        derivative = (plan.reference(t + h).icp_xy - plan.reference(t - h).icp_xy) / (2 * h)
        expected = OMEGA_PER_S * (reference.icp_xy - reference.cmp_xy)
        np.testing.assert_allclose(derivative, expected, atol=1e-6, err_msg=f"t = {t}")
        np.testing.assert_allclose(reference.icp_velocity_xy, derivative, atol=1e-6)


def test_the_reference_cmp_moves_linearly_through_each_segment() -> None:
    plan = _walking_plan()
    for start_s, segment in zip(plan.segment_start_times_s, plan.segments):
        for fraction in (0.0, 0.25, 0.9):
            cmp_xy = plan.reference(start_s + fraction * segment.duration_s).cmp_xy
            expected = segment.start_xy + fraction * (segment.end_xy - segment.start_xy)
            np.testing.assert_allclose(cmp_xy, expected, atol=1e-12)


def test_the_icp_is_continuous_across_segment_boundaries() -> None:
    plan = _walking_plan()
    eps = 1e-9
    for boundary_s in (*plan.segment_start_times_s[1:], plan.end_time_s):
        before = plan.reference(boundary_s - eps).icp_xy
        after = plan.reference(boundary_s).icp_xy
        np.testing.assert_allclose(before, after, atol=1e-7, err_msg=f"at {boundary_s}")


def test_the_segment_times_add_up_from_the_start_time() -> None:
    plan = _walking_plan(start_time_s=2.0)
    assert plan.segment_start_times_s == pytest.approx((2.0, 2.4, 3.0, 3.2, 3.8, 4.1))
    assert plan.end_time_s == pytest.approx(5.1)


def test_the_icp_comes_to_rest_over_the_last_cmp_at_the_end() -> None:
    plan = _walking_plan()
    rest = plan.segments[-1].end_xy
    just_before = plan.reference(plan.end_time_s - 1e-9)
    np.testing.assert_allclose(just_before.icp_xy, rest, atol=1e-7)
    np.testing.assert_allclose(just_before.icp_velocity_xy, 0.0, atol=1e-6)
    for t in (plan.end_time_s, plan.end_time_s + 10.0):
        reference = plan.reference(t)
        np.testing.assert_array_equal(reference.icp_xy, rest)
        np.testing.assert_array_equal(reference.cmp_xy, rest)
        np.testing.assert_array_equal(reference.icp_velocity_xy, np.zeros(2))


def test_the_initial_icp_is_the_reference_at_the_start_time() -> None:
    plan = _walking_plan()
    np.testing.assert_allclose(
        plan.initial_icp_xy, plan.reference(plan.start_time_s).icp_xy, atol=1e-12
    )
    # the ICP leads the CMP: it starts on the far side of the first CMP from the first target
    assert plan.initial_icp_xy[1] < 0.0


def test_constant_cmp_segments_follow_the_closed_form() -> None:
    first, second = np.array([0.1, -0.05]), np.array([0.4, 0.2])
    plan = CapturePointPlan(
        0.0, [CmpSegment(0.7, first, first), CmpSegment(0.5, second, second)], OMEGA_PER_S
    )
    for t in np.linspace(0.0, 0.69, 12):
        # xi(t) = r1 + (xi(T1) - r1) exp(omega (t - T1)), with xi(T1) = r2 at rest over r2
        expected = first + (second - first) * math.exp(OMEGA_PER_S * (t - 0.7))
        np.testing.assert_allclose(plan.reference(t).icp_xy, expected, atol=1e-12)
    for t in np.linspace(0.7, 1.19, 8):
        np.testing.assert_allclose(plan.reference(t).icp_xy, second, atol=1e-12)


def test_a_plan_needs_a_segment() -> None:
    with pytest.raises(ValueError, match="at least one CMP segment"):
        CapturePointPlan(0.0, [], OMEGA_PER_S)


@pytest.mark.parametrize("duration_s", [0.0, -0.1, math.nan])
def test_a_segment_of_non_positive_duration_is_refused(duration_s: float) -> None:
    good = CmpSegment(0.5, np.zeros(2), np.zeros(2))
    bad = CmpSegment(duration_s, np.zeros(2), np.ones(2))
    with pytest.raises(ValueError, match="durations must be positive"):
        CapturePointPlan(0.0, [good, bad], OMEGA_PER_S)
