"""The command parsers both robots share: what they refuse, and what they return."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import dexterous_hand_command_t, gripper_command_t, whole_body_trajectory_t
from robot.command_api.command_errors import CommandRejectedError
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.command_api.command_parsing import (
    check_step_reach,
    gripper_slides,
    hand_command,
    trajectory_frame,
    whole_body_command,
)
from robot.model import load_robot_description

DESCRIPTION = load_robot_description()


def test_trajectory_frames_take_any_spelling_and_unknown_ones_list_the_known() -> None:
    poses = {"MidFeetZUp": pin.SE3(np.eye(3), np.array([1.0, 2.0, 0.0]))}
    assert trajectory_frame("mid_feet", poses).translation[1] == 2.0
    assert trajectory_frame("World", poses).isIdentity()
    with pytest.raises(CommandRejectedError, match="unknown trajectory frame 'door'; known: world"):
        trajectory_frame("door", poses)


def test_a_whole_body_replay_drops_the_leg_joints_and_keeps_the_rest() -> None:
    message = whole_body_trajectory_t()
    message.joint_names = ["left_knee", "neck_yaw"]
    message.num_joints, message.num_waypoints = 2, 1
    message.time_s, message.positions = [1.0], [[0.5, 0.2]]
    command = whole_body_command(message, DESCRIPTION)
    assert command.joint_indices == (DESCRIPTION.joint_index("neck_yaw"),)
    np.testing.assert_array_equal(command.positions, [[0.2]])
    message.joint_names = ["left_kne", "neck_yaw"]
    with pytest.raises(CommandRejectedError, match="unknown joint 'left_kne'"):
        whole_body_command(message, DESCRIPTION)


def test_hand_and_gripper_commands_go_to_the_side_that_carries_them() -> None:
    hand = dexterous_hand_command_t()
    hand.side, hand.positions, hand.velocities = 0, [0.1] * 6, [0.0] * 6
    assert hand_command(hand, DESCRIPTION).positions[0] == 0.1
    hand.positions = [math.nan] * 6
    with pytest.raises(CommandRejectedError, match="hand positions is not finite"):
        hand_command(hand, DESCRIPTION)
    gripper = gripper_command_t()
    gripper.side, gripper.aperture, gripper.force_limit = 1, 0.06, 10.0
    np.testing.assert_allclose(gripper_slides(gripper, DESCRIPTION), [0.02, 0.02])
    gripper.side = 0
    with pytest.raises(CommandRejectedError, match="not a gripper"):
        gripper_slides(gripper, DESCRIPTION)


def test_a_step_beyond_the_legs_reach_is_refused() -> None:
    other = pin.SE3.Identity()
    near = pin.SE3(np.eye(3), np.array([0.5, 0.0, 0.0]))
    check_step_reach(near, other, "footstep 0", COMMAND_LIMITS)
    with pytest.raises(CommandRejectedError, match="footstep 1 is out of reach"):
        far = pin.SE3(np.eye(3), np.array([0.7, 0.0, 0.0]))
        check_step_reach(far, other, "footstep 1", COMMAND_LIMITS)
