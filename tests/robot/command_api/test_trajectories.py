"""The minimum-jerk pieces and the trajectory queue every accepted command plays through."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot.command_api.trajectories import (
    MINIMUM_JERK_PEAK_SPEED_RATIO,
    JointTrajectory,
    PoseTrajectory,
    Segment,
    TrajectoryQueue,
    interpolate_pose,
    minimum_jerk,
)

fractions = st.floats(min_value=-1.0, max_value=2.0, allow_nan=False)


@given(fractions, fractions)
def test_minimum_jerk_is_clipped_monotonic_and_within_zero_and_one(a: float, b: float) -> None:
    low, high = sorted((a, b))
    assert 0.0 <= minimum_jerk(low) <= minimum_jerk(high) <= 1.0


def test_minimum_jerk_starts_and_ends_at_rest_and_is_symmetric() -> None:
    assert minimum_jerk(0.0) == 0.0 and minimum_jerk(1.0) == 1.0
    assert minimum_jerk(0.5) == 0.5
    step = 1e-6
    assert minimum_jerk(step) / step < 1e-9  # no speed at the start
    assert (1.0 - minimum_jerk(1.0 - step)) / step < 1e-9


def test_the_peak_speed_ratio_is_the_profile_s_speed_at_mid_segment() -> None:
    step = 1e-6
    speed = (minimum_jerk(0.5 + step) - minimum_jerk(0.5 - step)) / (2 * step)
    assert abs(speed - MINIMUM_JERK_PEAK_SPEED_RATIO) < 1e-6


@settings(max_examples=50)
@given(
    # gaps of zero (two waypoints at one time) or of at least a millisecond
    st.lists(st.just(0.0) | st.floats(min_value=1e-3, max_value=2.0), min_size=1, max_size=4),
    st.floats(min_value=-1.0, max_value=10.0),
)
def test_a_joint_trajectory_passes_its_waypoints_and_stays_within_them(
    gaps_s: list[float], now_s: float
) -> None:
    times_s = tuple(np.cumsum(gaps_s))
    positions = np.array([[float(i + 1)] for i in range(len(times_s))])
    trajectory = JointTrajectory(1.0, np.array([0.0]), times_s, positions)
    value = trajectory.sample(now_s)[0]
    assert 0.0 <= value <= len(times_s)
    for index, (time_s, waypoint) in enumerate(zip(times_s, positions)):
        if index + 1 < len(times_s) and times_s[index + 1] == time_s:
            continue  # of waypoints at one time, the last holds then
        # just past the waypoint's time: the next segment starts from it
        np.testing.assert_allclose(trajectory.sample(1.0 + time_s + 1e-9), waypoint, atol=1e-6)
    np.testing.assert_allclose(trajectory.final(), positions[-1])
    assert trajectory.end_time_s == 1.0 + times_s[-1]


def test_before_its_start_a_trajectory_holds_its_start() -> None:
    trajectory = JointTrajectory(2.0, np.array([0.3]), (1.0,), np.array([[1.0]]))
    np.testing.assert_allclose(trajectory.sample(0.0), [0.3])


rotations = st.tuples(*[st.floats(min_value=-3.0, max_value=3.0)] * 3)


@given(rotations, rotations, st.floats(min_value=0.0, max_value=1.0))
def test_pose_interpolation_ends_on_both_poses_and_turns_less_than_the_whole(
    rpy_a: tuple[float, float, float], rpy_b: tuple[float, float, float], fraction: float
) -> None:
    a = pin.SE3(pin.utils.rpyToMatrix(*rpy_a), np.zeros(3))
    b = pin.SE3(pin.utils.rpyToMatrix(*rpy_b), np.array([1.0, 2.0, 3.0]))
    assert interpolate_pose(a, b, 0.0).isApprox(a, 1e-9)
    assert interpolate_pose(a, b, 1.0).isApprox(b, 1e-6)
    middle = interpolate_pose(a, b, fraction)
    whole = np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))
    part = np.linalg.norm(pin.log3(a.rotation.T @ middle.rotation))
    assert part <= whole + 1e-9


def test_a_swing_arc_rises_its_apex_above_the_higher_end_mid_segment() -> None:
    start = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.0]))
    end = pin.SE3(np.eye(3), np.array([0.4, 0.0, 0.1]))
    swing = PoseTrajectory(0.0, start, (1.0,), (end,), (0.08,))
    assert swing.sample(0.5).translation[2] == pytest.approx(0.1 + 0.08)
    assert swing.sample(1.0).isApprox(end)


def _segment(
    command_id: int, start_s: float, end: float, start: float = 0.0
) -> Segment[np.ndarray]:
    trajectory = JointTrajectory(start_s, np.array([start]), (1.0,), np.array([[end]]))
    return Segment(command_id, trajectory, kind=0)


def test_the_queue_plays_in_order_and_applies_each_final_value_once() -> None:
    queue: TrajectoryQueue[np.ndarray] = TrajectoryQueue()
    assert queue.advance(0.0) is None and queue.current() is None
    queue.override(_segment(1, 0.0, 1.0))
    queue.queue(_segment(2, queue.queue_start_s(0.0), 2.0, start=1.0))
    assert queue.queue_start_s(0.0) == 2.0
    np.testing.assert_allclose(queue.advance(0.5), [0.5])
    # a step over the first segment's end lands on the second's value, not in between
    np.testing.assert_allclose(queue.advance(1.5), [1.5])
    assert queue.current().command_id == 2 and queue.last.command_id == 1
    np.testing.assert_allclose(queue.advance(5.0), [2.0])
    assert queue.segments == [] and queue.current().command_id == 2
    assert queue.advance(6.0) is None  # nothing plays: the state holds


def test_override_drops_the_queued_and_clear_remembers_the_one_playing() -> None:
    queue: TrajectoryQueue[np.ndarray] = TrajectoryQueue()
    queue.override(_segment(1, 0.0, 1.0))
    queue.queue(_segment(2, 1.0, 2.0))
    queue.override(_segment(3, 0.2, -1.0))
    assert [s.command_id for s in queue.segments] == [3]
    queue.clear()
    assert queue.segments == [] and queue.last.command_id == 3 and queue.tail().command_id == 3
