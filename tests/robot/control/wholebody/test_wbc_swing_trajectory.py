"""The swing sole: rests at both ends, clears the apex, and its derivatives match its path."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from robot.control.wholebody.swing_trajectory import SwingTrajectory

_RATE_PER_S = 1.0 / 0.7


def _start() -> pin.SE3:
    return pin.SE3(pin.utils.rpyToMatrix(0.02, -0.01, 0.3), np.array([0.1, 0.09, 0.0]))


def _end(height_m: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.utils.rpyToMatrix(-0.05, 0.1, 0.9), np.array([0.45, 0.2, height_m]))


def _swing(end_height_m: float = 0.0) -> SwingTrajectory:
    return SwingTrajectory(_start(), _end(end_height_m), height_m=0.08)


def _assert_poses_equal(actual: pin.SE3, expected: pin.SE3) -> None:
    np.testing.assert_allclose(actual.translation, expected.translation, atol=1e-12)
    np.testing.assert_allclose(actual.rotation, expected.rotation, atol=1e-12)


def test_the_swing_starts_at_lift_off_with_zero_velocity() -> None:
    sample = _swing().sample(0.0, _RATE_PER_S)
    _assert_poses_equal(sample.pose, _start())
    np.testing.assert_array_equal(sample.velocity, np.zeros(6))


def test_the_swing_ends_at_touchdown_with_zero_velocity() -> None:
    sample = _swing().sample(1.0, _RATE_PER_S)
    _assert_poses_equal(sample.pose, _end())
    np.testing.assert_allclose(sample.velocity, np.zeros(6), atol=1e-15)


@pytest.mark.parametrize("s", [0.0, 1.0])
def test_the_horizontal_and_angular_accelerations_vanish_at_both_ends(s: float) -> None:
    acceleration = _swing().sample(s, _RATE_PER_S).acceleration
    np.testing.assert_allclose(acceleration[[0, 1, 3, 4, 5]], 0.0, atol=1e-15)


@pytest.mark.parametrize("s", [0.0, 1.0])
def test_the_vertical_acceleration_vanishes_at_both_ends(s: float) -> None:
    acceleration = _swing().sample(s, _RATE_PER_S).acceleration
    assert acceleration[2] == pytest.approx(0.0, abs=1e-9)


def test_phases_outside_zero_to_one_are_clamped_to_the_ends() -> None:
    swing = _swing()
    _assert_poses_equal(swing.sample(-0.2, _RATE_PER_S).pose, _start())
    _assert_poses_equal(swing.sample(1.3, _RATE_PER_S).pose, _end())
    np.testing.assert_allclose(swing.sample(1.3, _RATE_PER_S).velocity, 0.0, atol=1e-15)


@pytest.mark.parametrize("end_height_m", [0.0, 0.1, -0.1])
def test_the_highest_point_is_the_swing_height_above_the_higher_end(end_height_m: float) -> None:
    swing = _swing(end_height_m)
    heights = [swing.sample(s, 1.0).pose.translation[2] for s in np.linspace(0.0, 1.0, 2001)]
    assert max(heights) == pytest.approx(max(0.0, end_height_m) + 0.08, abs=1e-4)
    middle = swing.sample(0.5, _RATE_PER_S).pose.translation
    np.testing.assert_allclose(middle[:2], 0.5 * (_start().translation + _end().translation)[:2])


def test_on_level_ground_the_midpoint_is_the_highest_point() -> None:
    swing = _swing()
    heights = [swing.sample(s, 1.0).pose.translation[2] for s in np.linspace(0.0, 1.0, 1001)]
    assert max(heights) == pytest.approx(0.08, abs=1e-12)


def test_on_a_step_up_the_sole_never_rises_above_the_apex() -> None:
    swing = _swing(end_height_m=0.1)
    heights = [swing.sample(s, 1.0).pose.translation[2] for s in np.linspace(0.0, 1.0, 1001)]
    assert max(heights) <= 0.18 + 1e-6


def _rotation_rate(before: pin.SE3, after: pin.SE3, step_s: float) -> np.ndarray:
    # world-axes angular velocity of a rotation moving from before to after
    return np.asarray(pin.log3(after.rotation @ before.rotation.T)) / step_s


@pytest.mark.parametrize("end_height_m", [0.0, 0.1])
@pytest.mark.parametrize("s", [0.05, 0.3, 0.5, 0.77, 0.96])
def test_the_velocity_is_the_time_derivative_of_the_pose(s: float, end_height_m: float) -> None:
    swing = _swing(end_height_m)
    h = 1e-6
    t = s / _RATE_PER_S
    before = swing.sample(_RATE_PER_S * (t - h), _RATE_PER_S).pose
    after = swing.sample(_RATE_PER_S * (t + h), _RATE_PER_S).pose
    velocity = swing.sample(s, _RATE_PER_S).velocity
    linear = (after.translation - before.translation) / (2 * h)
    np.testing.assert_allclose(velocity[:3], linear, atol=1e-7)
    np.testing.assert_allclose(velocity[3:], _rotation_rate(before, after, 2 * h), atol=1e-7)
    # the rotation really moves, so the angular check is not of zeros
    assert np.linalg.norm(velocity[3:]) > 1e-3


@pytest.mark.parametrize("end_height_m", [0.0, 0.1])
@pytest.mark.parametrize("s", [0.05, 0.3, 0.5, 0.77, 0.96])
def test_the_acceleration_is_the_time_derivative_of_the_velocity(
    s: float, end_height_m: float
) -> None:
    swing = _swing(end_height_m)
    h = 1e-6
    t = s / _RATE_PER_S
    before = swing.sample(_RATE_PER_S * (t - h), _RATE_PER_S).velocity
    after = swing.sample(_RATE_PER_S * (t + h), _RATE_PER_S).velocity
    acceleration = swing.sample(s, _RATE_PER_S).acceleration
    np.testing.assert_allclose(acceleration, (after - before) / (2 * h), atol=1e-6)
    # and the linear part is the second difference of the position
    positions = [
        swing.sample(_RATE_PER_S * (t + k * 1e-4), _RATE_PER_S).pose.translation for k in (-1, 0, 1)
    ]
    second = (positions[0] - 2 * positions[1] + positions[2]) / 1e-8
    np.testing.assert_allclose(acceleration[:3], second, atol=1e-5)


def test_a_faster_phase_rate_scales_velocity_and_acceleration() -> None:
    swing = _swing()
    slow, fast = swing.sample(0.3, 1.0), swing.sample(0.3, 2.0)
    _assert_poses_equal(fast.pose, slow.pose)
    np.testing.assert_allclose(fast.velocity, 2.0 * slow.velocity)
    np.testing.assert_allclose(fast.acceleration, 4.0 * slow.acceleration)
