"""PD feedback of the motion tasks: zero at the target, and towards it."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from robot.control.wholebody.motion_task import (
    PdGains,
    critically_damped,
    orientation_feedback,
    pose_feedback,
)

_LINEAR = PdGains(100.0, 20.0)
_ANGULAR = PdGains(50.0, 10.0)
_ACTUAL = pin.SE3(pin.utils.rpyToMatrix(0.3, -0.2, 1.1), np.array([0.4, -0.1, 0.9]))


def test_critically_damped_gains_have_kd_twice_the_root_of_kp() -> None:
    assert critically_damped(100.0) == PdGains(100.0, 20.0)
    assert critically_damped(49.0, damping_ratio=0.5).kd == pytest.approx(7.0)


def test_pose_feedback_is_zero_at_the_target_at_rest() -> None:
    np.testing.assert_allclose(
        pose_feedback(_ACTUAL, _ACTUAL, np.zeros(6), _LINEAR, _ANGULAR), 0.0, atol=1e-12
    )


def test_pose_feedback_at_the_target_is_the_feed_forward() -> None:
    feed_forward = np.arange(6.0)
    acceleration = pose_feedback(
        _ACTUAL, _ACTUAL, np.zeros(6), _LINEAR, _ANGULAR, feed_forward=feed_forward
    )
    np.testing.assert_allclose(acceleration, feed_forward, atol=1e-12)


def test_pose_feedback_pulls_the_position_towards_the_target() -> None:
    offset = np.array([0.01, -0.02, 0.005])
    desired = pin.SE3(_ACTUAL.rotation, _ACTUAL.translation + offset)
    acceleration = pose_feedback(desired, _ACTUAL, np.zeros(6), _LINEAR, _ANGULAR)
    np.testing.assert_allclose(acceleration[:3], _LINEAR.kp * offset, atol=1e-12)
    np.testing.assert_allclose(acceleration[3:], 0.0, atol=1e-12)


@pytest.mark.parametrize("axis_in_world", [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.3, -0.5, 0.8]])
def test_pose_feedback_turns_about_the_world_axis_of_the_error(
    axis_in_world: list[float],
) -> None:
    # the target is the actual rotation turned 0.02 rad about a world axis
    error = 0.02 * np.array(axis_in_world) / np.linalg.norm(axis_in_world)
    desired = pin.SE3(pin.exp3(error) @ _ACTUAL.rotation, _ACTUAL.translation)
    acceleration = pose_feedback(desired, _ACTUAL, np.zeros(6), _LINEAR, _ANGULAR)
    np.testing.assert_allclose(acceleration[3:], _ANGULAR.kp * error, atol=1e-12)
    np.testing.assert_allclose(acceleration[:3], 0.0, atol=1e-12)


def test_pose_feedback_damps_the_velocity_error() -> None:
    velocity = np.array([0.1, 0.0, -0.2, 0.0, 0.3, 0.0])
    desired_velocity = np.array([0.1, 0.0, 0.0, 0.0, 0.0, 0.0])
    acceleration = pose_feedback(
        _ACTUAL, _ACTUAL, velocity, _LINEAR, _ANGULAR, desired_velocity=desired_velocity
    )
    np.testing.assert_allclose(
        acceleration, [0.0, 0.0, 20.0 * 0.2, 0.0, -10.0 * 0.3, 0.0], atol=1e-12
    )


def test_pose_feedback_drives_a_double_integrator_to_the_target() -> None:
    # a large error, integrated: the gains' signs and the rotation error's frame must be right
    desired = pin.SE3(pin.utils.rpyToMatrix(-0.8, 0.6, -1.5), np.array([0.0, 0.3, 1.2]))
    pose, velocity = pin.SE3(_ACTUAL), np.zeros(6)
    gains = critically_damped(100.0)
    dt = 1e-3
    for _ in range(2000):
        acceleration = pose_feedback(desired, pose, velocity, gains, gains)
        velocity = velocity + dt * acceleration
        rotation = pin.exp3(dt * velocity[3:]) @ pose.rotation
        pose = pin.SE3(rotation, pose.translation + dt * velocity[:3])
    np.testing.assert_allclose(pose.translation, desired.translation, atol=1e-4)
    assert np.linalg.norm(pin.log3(pose.rotation.T @ desired.rotation)) < 1e-4


def test_orientation_feedback_is_zero_at_the_target_at_rest() -> None:
    rotation = _ACTUAL.rotation
    np.testing.assert_allclose(
        orientation_feedback(rotation, rotation, np.zeros(3), _ANGULAR), 0.0, atol=1e-12
    )


def test_orientation_feedback_turns_towards_the_target_and_damps() -> None:
    error = np.array([0.0, 0.01, -0.015])
    desired = pin.exp3(error) @ _ACTUAL.rotation
    acceleration = orientation_feedback(desired, _ACTUAL.rotation, np.zeros(3), _ANGULAR)
    np.testing.assert_allclose(acceleration, _ANGULAR.kp * error, atol=1e-12)
    angular_velocity = np.array([0.2, 0.0, 0.0])
    damped = orientation_feedback(
        _ACTUAL.rotation,
        _ACTUAL.rotation,
        angular_velocity,
        _ANGULAR,
        desired_angular_velocity=np.array([0.0, 0.1, 0.0]),
    )
    np.testing.assert_allclose(damped, _ANGULAR.kd * np.array([-0.2, 0.1, 0.0]), atol=1e-12)


def test_orientation_feedback_takes_the_short_way_round() -> None:
    # a target turned pi + 0.1 rad one way is pi - 0.1 rad the other way
    turned = pin.exp3(np.array([0.0, 0.0, math.pi + 0.1])) @ _ACTUAL.rotation
    acceleration = orientation_feedback(turned, _ACTUAL.rotation, np.zeros(3), PdGains(1.0, 0.0))
    np.testing.assert_allclose(acceleration, [0.0, 0.0, -(math.pi - 0.1)], atol=1e-9)
