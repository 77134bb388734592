"""Checking a ROBOT_STATE message and laying it out for pinocchio."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import robot_state_estimate_t, twist3d_t
from robot.command_api.lcm_conversions import pose_message, vector_message
from robot.control.wholebody.controller_errors import ControllerError
from robot.control.wholebody.robot_state import robot_state_from_message
from robot.control.wholebody.whole_body_model import WholeBodyModel
from robot.model.robot_description import RobotDescription

_YAW_RAD = 0.6


def _message(description: RobotDescription) -> robot_state_estimate_t:
    # as StateEstimator._message builds it
    joints = len(description.joint_names)
    message = robot_state_estimate_t()
    message.utime = 12_345_678
    message.pelvis_pose = pose_message(
        pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, _YAW_RAD), np.array([0.5, -0.25, 0.92]))
    )
    twist = twist3d_t()
    twist.linear = vector_message([0.1, 0.2, 0.3])
    twist.angular = vector_message([0.4, 0.5, 0.6])
    message.pelvis_twist = twist
    message.num_joints = joints
    message.joint_names = list(description.joint_names)
    message.position = [0.01 * i for i in range(joints)]
    message.velocity = [-0.02 * i for i in range(joints)]
    message.left_foot_in_contact = True
    message.right_foot_in_contact = False
    return message


def test_the_state_is_laid_out_for_pinocchio(description: RobotDescription) -> None:
    message = _message(description)
    state = robot_state_from_message(message, description)
    joints = len(description.joint_names)
    assert state.q.shape == (7 + joints,)
    assert state.v.shape == (6 + joints,)
    np.testing.assert_allclose(state.q[:3], [0.5, -0.25, 0.92])
    # x y z w: a yaw about z
    half = 0.5 * _YAW_RAD
    np.testing.assert_allclose(state.q[3:7], [0.0, 0.0, math.sin(half), math.cos(half)], atol=1e-12)
    np.testing.assert_allclose(state.q[7:], message.position)
    np.testing.assert_allclose(state.v[:6], [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    np.testing.assert_allclose(state.v[6:], message.velocity)
    assert state.contacts == {"LEFT": True, "RIGHT": False}
    assert state.utime == 12_345_678
    assert state.time_s == pytest.approx(12.345678)


def test_pinocchio_places_the_pelvis_where_the_message_says(
    description: RobotDescription,
) -> None:
    state = robot_state_from_message(_message(description), description)
    model = WholeBodyModel(description)
    model.update(state.q, state.v)
    pelvis = model.pose("pelvis")
    np.testing.assert_allclose(pelvis.translation, [0.5, -0.25, 0.92], atol=1e-12)
    np.testing.assert_allclose(pelvis.rotation, pin.utils.rpyToMatrix(0, 0, _YAW_RAD), atol=1e-12)
    # the twist is the pelvis frame's: its world angular velocity is R w
    expected = pin.utils.rpyToMatrix(0, 0, _YAW_RAD) @ np.array([0.4, 0.5, 0.6])
    np.testing.assert_allclose(model.velocity("pelvis")[3:], expected, atol=1e-12)


def test_a_nearly_unit_quaternion_is_normalized(description: RobotDescription) -> None:
    message = _message(description)
    o = message.pelvis_pose.orientation
    o.w, o.x, o.y, o.z = (1.0005 * c for c in (o.w, o.x, o.y, o.z))
    state = robot_state_from_message(message, description)
    assert np.linalg.norm(state.q[3:7]) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize(
    "spoil",
    [
        lambda m: setattr(m.pelvis_pose.position, "x", math.nan),
        lambda m: setattr(m.pelvis_pose.orientation, "w", math.nan),
        lambda m: setattr(m.pelvis_twist.linear, "z", math.inf),
        lambda m: setattr(m.pelvis_twist.angular, "y", math.nan),
        lambda m: m.position.__setitem__(3, math.nan),
    ],
    ids=["position", "orientation", "linear_velocity", "angular_velocity", "joint_position"],
)
def test_a_value_that_is_not_finite_is_refused(description: RobotDescription, spoil) -> None:
    message = _message(description)
    spoil(message)
    with pytest.raises(ControllerError, match="not finite"):
        robot_state_from_message(message, description)


def test_a_joint_velocity_that_is_not_finite_is_refused(description: RobotDescription) -> None:
    message = _message(description)
    message.velocity[5] = math.nan
    with pytest.raises(ControllerError, match="not finite in: velocity of "):
        robot_state_from_message(message, description)


@pytest.mark.parametrize("scale", [0.0, 0.5, 1.1])
def test_an_orientation_that_is_not_a_unit_quaternion_is_refused(
    description: RobotDescription, scale: float
) -> None:
    message = _message(description)
    o = message.pelvis_pose.orientation
    o.w, o.x, o.y, o.z = (scale * c for c in (o.w, o.x, o.y, o.z))
    with pytest.raises(ControllerError, match="not a unit quaternion"):
        robot_state_from_message(message, description)


def test_a_missing_joint_is_named(description: RobotDescription) -> None:
    message = _message(description)
    dropped = message.joint_names[4]
    for name in ("joint_names", "position", "velocity"):
        getattr(message, name).pop(4)
    message.num_joints -= 1
    with pytest.raises(ControllerError, match=rf"missing: {dropped}; unknown: none"):
        robot_state_from_message(message, description)


def test_an_unknown_joint_is_named(description: RobotDescription) -> None:
    message = _message(description)
    replaced = message.joint_names[2]
    message.joint_names[2] = "tail_wag"
    with pytest.raises(ControllerError, match=rf"missing: {replaced}; unknown: tail_wag"):
        robot_state_from_message(message, description)


def test_joints_out_of_model_order_are_refused(description: RobotDescription) -> None:
    message = _message(description)
    message.joint_names[0], message.joint_names[1] = message.joint_names[1], message.joint_names[0]
    with pytest.raises(ControllerError, match="missing: none; unknown: none.*model order"):
        robot_state_from_message(message, description)


@pytest.mark.parametrize("field", ["position", "velocity", "joint_names"])
def test_arrays_of_the_wrong_length_are_refused(description: RobotDescription, field: str) -> None:
    message = _message(description)
    getattr(message, field).pop()
    with pytest.raises(ControllerError, match="joint arrays disagree"):
        robot_state_from_message(message, description)


def test_a_wrong_joint_count_is_refused(description: RobotDescription) -> None:
    message = _message(description)
    message.num_joints += 1
    with pytest.raises(ControllerError, match=rf"num_joints {message.num_joints}"):
        robot_state_from_message(message, description)
