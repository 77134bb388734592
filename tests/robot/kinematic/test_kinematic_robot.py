"""Tests of KinematicRobot: every command kind, queueing, walking, IK and refusals."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import (
    arm_trajectory_t,
    channels,
    chest_trajectory_t,
    controller_status_t,
    dexterous_hand_command_t,
    foot_trajectory_t,
    footstep_list_t,
    footstep_status_t,
    footstep_t,
    gripper_command_t,
    hand_pose_trajectory_t,
    neck_trajectory_t,
    pelvis_trajectory_t,
    se3_waypoint_t,
    so3_waypoint_t,
    twist3d_t,
    vector3d_t,
    whole_body_trajectory_t,
)
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.command_api.lcm_conversions import pose_message
from robot.kinematic import TASK_NAMES, KinematicRobot
from robot.model import load_robot_description
from robot.model.robot_description import RobotDescription

PERIOD_S = 0.004


@pytest.fixture(scope="module")
def description() -> RobotDescription:
    return load_robot_description()


@pytest.fixture
def robot(description: RobotDescription) -> KinematicRobot:
    return KinematicRobot(description)


def _run(robot: KinematicRobot, duration_s: float) -> None:
    ticks = int(round(duration_s / PERIOD_S))
    start_s = robot.now_s
    for tick in range(1, ticks + 1):
        robot.step(start_s + tick * PERIOD_S)


def _joints(robot: KinematicRobot, description: RobotDescription, group: str) -> np.ndarray:
    return robot.joint_positions[list(description.joint_indices(group))]


def _neck(command_id: int, yaw: float, pitch: float, mode: int = 0, time_s: float = 1.0):
    message = neck_trajectory_t()
    message.command_id, message.execution_mode = command_id, mode
    message.num_waypoints = 1
    message.time_s, message.yaw, message.pitch = [time_s], [yaw], [pitch]
    return message


def _arm(command_id: int, side: int, positions: list[float], mode: int = 0):
    message = arm_trajectory_t()
    message.command_id, message.side, message.execution_mode = command_id, side, mode
    message.num_waypoints = 1
    message.time_s = [1.0]
    message.positions = [positions]
    message.velocities = [[0.0] * 7]
    return message


def _se3_waypoint(time_s: float, pose: pin.SE3) -> se3_waypoint_t:
    waypoint = se3_waypoint_t()
    waypoint.time_s = time_s
    waypoint.pose = pose_message(pose)
    waypoint.twist = twist3d_t()
    waypoint.twist.linear, waypoint.twist.angular = vector3d_t(), vector3d_t()
    return waypoint


def _hand_pose(command_id: int, side: int, pose_in_world: pin.SE3):
    message = hand_pose_trajectory_t()
    message.command_id, message.side, message.execution_mode = command_id, side, 0
    message.frame_name = "world"
    message.control_frame = pose_message(pin.SE3.Identity())
    message.position_weights = vector3d_t()
    message.orientation_weights = vector3d_t()
    message.orientation_weights.x = message.orientation_weights.y = -1.0
    message.orientation_weights.z = -1.0
    message.num_waypoints = 1
    message.waypoints = [_se3_waypoint(1.0, pose_in_world)]
    return message


def _footsteps(command_id: int, steps: list[tuple[int, float, float]], mode: int = 0):
    message = footstep_list_t()
    message.command_id, message.execution_mode = command_id, mode
    message.swing_duration_s, message.swing_height_m = 0.6, 0.1
    message.transfer_duration_s, message.final_transfer_duration_s = 0.2, 0.3
    message.footsteps = []
    for index, (side, x_m, y_m) in enumerate(steps):
        footstep = footstep_t()
        footstep.footstep_id = command_id * 100 + index
        footstep.side = side
        footstep.sole_pose = pose_message(pin.SE3(np.eye(3), np.array([x_m, y_m, 0.0])))
        message.footsteps.append(footstep)
    message.num_footsteps = len(message.footsteps)
    return message


def _assert_done(robot: KinematicRobot, task: str, command_id: int) -> None:
    tracking = robot.task_tracking(task)
    assert tracking.command_id == command_id
    assert tracking.progress == 1.0
    assert tracking.linear_error < 1e-3
    assert tracking.angular_error < 1e-3


def test_starts_standing_with_the_feet_at_the_origin(
    robot: KinematicRobot, description: RobotDescription
) -> None:
    mid_feet = robot.frame_pose_in_world("MidFeetZUp")
    np.testing.assert_allclose(mid_feet.translation, 0.0, atol=1e-9)
    np.testing.assert_allclose(mid_feet.rotation, np.eye(3), atol=1e-9)
    assert robot.frame_pose_in_world("LeftSole").translation[1] > 0.05
    assert robot.pelvis_pose_in_world.translation[2] == pytest.approx(
        description.standing_pelvis_height_m
    )
    state = robot.state_message()
    assert state.left_foot_in_contact and state.right_foot_in_contact
    assert [t.task_name for t in robot.task_status_message().tasks] == list(TASK_NAMES)


def test_controller_status_is_labelled_kinematic(robot: KinematicRobot) -> None:
    status = robot.controller_status_message()
    assert status.qp_solver == "kinematic"
    assert status.walking_state == controller_status_t.STANDING
    assert status.footsteps_remaining == 0


def test_neck_reaches_its_target_with_progress_one(
    robot: KinematicRobot, description: RobotDescription
) -> None:
    assert robot.command(channels.CONTROLLER_NECK_TRAJECTORY, _neck(7, 0.5, 0.2)).accepted
    _run(robot, 0.5)
    halfway = robot.task_tracking("neck")
    assert halfway.active and 0.4 < halfway.progress < 0.6
    assert halfway.angular_error > 0.01
    _run(robot, 0.6)
    np.testing.assert_allclose(_joints(robot, description, "neck"), [0.5, 0.2])
    _assert_done(robot, "neck", 7)
    assert not robot.task_tracking("neck").active


def test_queue_appends_and_override_replaces(
    robot: KinematicRobot, description: RobotDescription
) -> None:
    robot.command(channels.CONTROLLER_NECK_TRAJECTORY, _neck(1, 0.5, 0.0))
    robot.command(channels.CONTROLLER_NECK_TRAJECTORY, _neck(2, -0.5, 0.0, mode=1))
    _run(robot, 1.2)
    assert robot.task_tracking("neck").command_id == 2
    assert _joints(robot, description, "neck")[0] < 0.5
    _run(robot, 1.0)
    np.testing.assert_allclose(_joints(robot, description, "neck"), [-0.5, 0.0])
    _assert_done(robot, "neck", 2)

    robot.command(channels.CONTROLLER_NECK_TRAJECTORY, _neck(3, 0.4, 0.0))
    robot.command(channels.CONTROLLER_NECK_TRAJECTORY, _neck(4, 0.0, 0.3))
    _run(robot, 1.1)
    np.testing.assert_allclose(_joints(robot, description, "neck"), [0.0, 0.3], atol=1e-9)
    _assert_done(robot, "neck", 4)


def test_arm_trajectory_reaches_its_target(
    robot: KinematicRobot, description: RobotDescription
) -> None:
    target = list(description.arm_preset("READY", "RIGHT"))
    assert robot.command(channels.CONTROLLER_ARM_TRAJECTORY, _arm(11, 1, target)).accepted
    _run(robot, 1.1)
    np.testing.assert_allclose(_joints(robot, description, "right_arm"), target, atol=1e-9)
    _assert_done(robot, "right_arm", 11)


def test_joint_targets_are_clamped_to_the_limits(
    robot: KinematicRobot, description: RobotDescription
) -> None:
    robot.command(channels.CONTROLLER_ARM_TRAJECTORY, _arm(12, 0, [9.0] * 7))
    _run(robot, 1.1)
    indices = list(description.joint_indices("left_arm"))
    np.testing.assert_allclose(robot.joint_positions[indices], description.position_upper[indices])
    everything = robot.joint_positions
    assert np.all(everything <= description.position_upper + 1e-12)
    assert np.all(everything >= description.position_lower - 1e-12)


def test_chest_joints_and_orientation(robot: KinematicRobot, description: RobotDescription) -> None:
    message = chest_trajectory_t()
    message.command_id, message.execution_mode, message.mode = 21, 0, chest_trajectory_t.MODE_JOINTS
    message.num_joint_waypoints = 1
    message.joint_time_s, message.joint_positions = [0.5], [[0.2, 0.3, 0.0]]
    message.frame_name, message.num_orientation_waypoints, message.orientation_waypoints = "", 0, []
    assert robot.command(channels.CONTROLLER_CHEST_TRAJECTORY, message).accepted
    _run(robot, 0.6)
    np.testing.assert_allclose(_joints(robot, description, "spine"), [0.2, 0.3, 0.0])
    _assert_done(robot, "spine", 21)

    message = chest_trajectory_t()
    message.command_id, message.execution_mode = 22, 0
    message.mode = chest_trajectory_t.MODE_ORIENTATION
    message.num_joint_waypoints, message.joint_time_s, message.joint_positions = 0, [], []
    message.frame_name = "world"
    waypoint = so3_waypoint_t()
    waypoint.time_s = 1.0
    waypoint.orientation = pose_message(
        pin.SE3(pin.utils.rpyToMatrix(0.1, 0.2, -0.3), np.zeros(3))
    ).orientation
    waypoint.angular_velocity = vector3d_t()
    message.num_orientation_waypoints, message.orientation_waypoints = 1, [waypoint]
    assert robot.command(channels.CONTROLLER_CHEST_TRAJECTORY, message).accepted
    _run(robot, 1.1)
    chest = robot.frame_pose_in_world("Chest").rotation
    error = pin.log3(chest.T @ pin.utils.rpyToMatrix(0.1, 0.2, -0.3))
    assert np.linalg.norm(error) < math.radians(1.0)
    _assert_done(robot, "spine", 22)

    waypoint.orientation = pose_message(
        pin.SE3(pin.utils.rpyToMatrix(0.8, 0.0, 0.0), np.zeros(3))
    ).orientation
    message.command_id = 23
    outcome = robot.command(channels.CONTROLLER_CHEST_TRAJECTORY, message)
    assert not outcome.accepted and "tilts more than" in outcome.reason
    # a well-formed command out of reach shows on its task: refused, at progress 0
    refused = robot.task_tracking("spine")
    assert refused.command_id == 23 and not refused.active and refused.progress == 0.0
    assert refused.angular_error > 0.5


def test_pelvis_height_and_pose(robot: KinematicRobot, description: RobotDescription) -> None:
    message = pelvis_trajectory_t()
    message.command_id, message.execution_mode = 31, 0
    message.mode = pelvis_trajectory_t.MODE_HEIGHT
    message.frame_name = "world"
    start = robot.pelvis_pose_in_world
    lower = pin.SE3(start.rotation, start.translation + np.array([0.0, 0.0, -0.1]))
    message.num_waypoints, message.waypoints = 1, [_se3_waypoint(1.0, lower)]
    assert robot.command(channels.CONTROLLER_PELVIS_TRAJECTORY, message).accepted
    _run(robot, 1.1)
    assert robot.pelvis_pose_in_world.translation[2] == pytest.approx(lower.translation[2])
    _assert_done(robot, "pelvis", 31)
    # the legs bend to keep the soles where they were
    assert robot.frame_pose_in_world("LeftSole").translation[2] == pytest.approx(0.0, abs=1e-5)

    shifted = pin.SE3(
        pin.utils.rpyToMatrix(0.0, 0.1, 0.2), lower.translation + np.array([0.05, 0.04, 0.0])
    )
    message.command_id, message.mode = 32, pelvis_trajectory_t.MODE_POSE
    message.waypoints = [_se3_waypoint(1.0, shifted)]
    assert robot.command(channels.CONTROLLER_PELVIS_TRAJECTORY, message).accepted
    _run(robot, 1.1)
    # the offset is taken over the measured mid-feet frame, which the leg IK leaves within 1e-6
    np.testing.assert_allclose(
        robot.pelvis_pose_in_world.homogeneous, shifted.homogeneous, atol=1e-6
    )
    _assert_done(robot, "pelvis", 32)
    assert robot.frame_pose_in_world("RightSole").translation[2] == pytest.approx(0.0, abs=1e-5)

    far = pin.SE3(np.eye(3), np.array([1.0, 0.0, 0.9]))
    message.command_id, message.waypoints = 33, [_se3_waypoint(1.0, far)]
    assert not robot.command(channels.CONTROLLER_PELVIS_TRAJECTORY, message).accepted


def test_single_foot_trajectory_lifts_and_places_the_foot(robot: KinematicRobot) -> None:
    message = foot_trajectory_t()
    message.command_id, message.side, message.execution_mode = 41, 0, 0
    message.frame_name = "world"
    start = robot.frame_pose_in_world("LeftSole")
    up = pin.SE3(start.rotation, start.translation + np.array([0.05, 0.0, 0.15]))
    message.num_waypoints, message.waypoints = 1, [_se3_waypoint(1.0, up)]
    message.load_at_end = False
    assert robot.command(channels.CONTROLLER_FOOT_TRAJECTORY, message).accepted
    # the weight first moves onto the other foot, as on the dynamic robot
    _run(robot, COMMAND_LIMITS.weight_shift_s - PERIOD_S)
    assert robot.task_tracking("left_foot").progress == 0.0
    assert robot.state_message().left_foot_in_contact
    _run(robot, 1.1)
    np.testing.assert_allclose(
        robot.frame_pose_in_world("LeftSole").translation, up.translation, atol=1e-5
    )
    _assert_done(robot, "left_foot", 41)
    assert not robot.state_message().left_foot_in_contact
    assert robot.state_message().right_foot_in_contact
    assert not robot.command(
        channels.CONTROLLER_FOOTSTEPS, _footsteps(1, [(0, 0.2, 0.09)])
    ).accepted

    down = pin.SE3(start.rotation, start.translation + np.array([0.1, 0.0, 0.0]))
    message.command_id, message.waypoints, message.load_at_end = (
        42,
        [_se3_waypoint(1.0, down)],
        True,
    )
    assert robot.command(channels.CONTROLLER_FOOT_TRAJECTORY, message).accepted
    _run(robot, 1.1)
    np.testing.assert_allclose(
        robot.frame_pose_in_world("LeftSole").translation, down.translation, atol=1e-5
    )
    # a loaded foot is a support foot again: its task is idle, as on the dynamic robot
    assert robot.state_message().left_foot_in_contact
    idle = robot.task_tracking("left_foot")
    assert idle.command_id == 0 and not idle.active and idle.progress == 1.0


def test_dexterous_hand_and_gripper(robot: KinematicRobot, description: RobotDescription) -> None:
    hand = dexterous_hand_command_t()
    hand.command_id, hand.side, hand.mode = 51, 0, dexterous_hand_command_t.MODE_POSITION
    hand.positions = [1.0, 1.0, 1.0, 1.0, 0.8, -0.5]
    hand.velocities = [2.0] * 6
    assert robot.command(channels.CONTROLLER_HAND_COMMAND, hand).accepted
    _run(robot, 1.0)
    np.testing.assert_allclose(_joints(robot, description, "left_hand"), hand.positions)
    _assert_done(robot, "left_hand", 51)

    hand.command_id, hand.mode, hand.velocities = (
        52,
        dexterous_hand_command_t.MODE_VELOCITY,
        [-1.0] * 6,
    )
    assert robot.command(channels.CONTROLLER_HAND_COMMAND, hand).accepted
    _run(robot, 2.0)
    indices = list(description.joint_indices("left_hand"))
    np.testing.assert_allclose(robot.joint_positions[indices], description.position_lower[indices])
    _assert_done(robot, "left_hand", 52)

    hand.side = 1
    assert "EZ_GRIPPER" in robot.command(channels.CONTROLLER_HAND_COMMAND, hand).reason

    gripper = gripper_command_t()
    gripper.command_id, gripper.side, gripper.aperture, gripper.force_limit = 61, 1, 0.06, 20.0
    assert robot.command(channels.CONTROLLER_GRIPPER_COMMAND, gripper).accepted
    _run(robot, 1.0)
    np.testing.assert_allclose(_joints(robot, description, "right_gripper"), [0.02, 0.02])
    _assert_done(robot, "right_gripper", 61)
    gripper.side = 0
    assert not robot.command(channels.CONTROLLER_GRIPPER_COMMAND, gripper).accepted


def test_whole_body_trajectory_drives_its_joints_and_pelvis(
    robot: KinematicRobot, description: RobotDescription
) -> None:
    message = whole_body_trajectory_t()
    message.command_id, message.execution_mode = 71, 0
    message.joint_names = ["neck_yaw", "spine_pitch", "left_elbow"]
    message.num_joints = 3
    message.time_s = [0.5, 1.0]
    message.positions = [[0.2, 0.1, 1.0], [0.4, 0.2, 1.5]]
    message.num_waypoints = 2
    message.frame_name = "world"
    pelvis = robot.pelvis_pose_in_world
    lower = pin.SE3(pelvis.rotation, pelvis.translation - np.array([0.0, 0.0, 0.05]))
    message.pelvis_poses = [pose_message(pelvis), pose_message(lower)]
    message.num_pelvis_poses = 2
    assert robot.command(channels.CONTROLLER_WHOLE_BODY_TRAJECTORY, message).accepted
    _run(robot, 1.1)
    for name, value in zip(message.joint_names, message.positions[-1]):
        assert robot.joint_positions[description.joint_index(name)] == pytest.approx(value)
    np.testing.assert_allclose(robot.pelvis_pose_in_world.translation, lower.translation, atol=1e-9)
    _assert_done(robot, "whole_body", 71)
    _assert_done(robot, "pelvis", 71)


def test_footsteps_land_as_planned_with_events_in_order(robot: KinematicRobot) -> None:
    plan = [(0, 0.3, 0.09), (1, 0.6, -0.09), (0, 0.6, 0.09)]
    assert robot.command(channels.CONTROLLER_FOOTSTEPS, _footsteps(5, plan)).accepted
    events = []
    states = set()
    for _ in range(int(3.0 / PERIOD_S)):
        robot.step(robot.now_s + PERIOD_S)
        events.extend(robot.take_footstep_events())
        status = robot.controller_status_message()
        states.add(status.walking_state)
        if status.walking_state == controller_status_t.SWING:
            assert status.current_footstep_id in (500, 501, 502)
            # the pelvis stays over the mid-feet of the soles as they move
            mid = robot.frame_pose_in_world("MidFeetZUp").translation
            assert robot.pelvis_pose_in_world.translation[0] == pytest.approx(
                mid[0] - 0.03, abs=1e-6
            )
    assert [(e.footstep_id, e.status) for e in events] == [
        (500, footstep_status_t.STARTED),
        (500, footstep_status_t.COMPLETED),
        (501, footstep_status_t.STARTED),
        (501, footstep_status_t.COMPLETED),
        (502, footstep_status_t.STARTED),
        (502, footstep_status_t.COMPLETED),
    ]
    # one step per transfer + swing
    times_s = [e.utime / 1e6 for e in events]
    assert times_s[2] - times_s[0] == pytest.approx(0.8, abs=1e-6)
    assert {controller_status_t.TRANSFER, controller_status_t.SWING} <= states
    np.testing.assert_allclose(
        robot.frame_pose_in_world("LeftSole").translation, [0.6, 0.09, 0.0], atol=1e-5
    )
    np.testing.assert_allclose(
        robot.frame_pose_in_world("RightSole").translation, [0.6, -0.09, 0.0], atol=1e-5
    )
    np.testing.assert_allclose(robot.pelvis_pose_in_world.translation[:2], [0.57, 0.0], atol=1e-6)
    status = robot.controller_status_message()
    assert status.walking_state == controller_status_t.STANDING and status.footsteps_remaining == 0
    _assert_done(robot, "footsteps", 5)


def test_queued_footsteps_follow_and_override_drops_the_rest(robot: KinematicRobot) -> None:
    robot.command(channels.CONTROLLER_FOOTSTEPS, _footsteps(1, [(0, 0.3, 0.09)]))
    robot.command(channels.CONTROLLER_FOOTSTEPS, _footsteps(2, [(1, 0.3, -0.09)], mode=1))
    assert robot.controller_status_message().footsteps_remaining == 2
    _run(robot, 2.5)
    np.testing.assert_allclose(
        robot.frame_pose_in_world("RightSole").translation, [0.3, -0.09, 0.0], atol=1e-5
    )

    robot.command(channels.CONTROLLER_FOOTSTEPS, _footsteps(3, [(0, 0.6, 0.09), (1, 0.9, -0.09)]))
    _run(robot, 0.3)  # into the first swing
    robot.command(channels.CONTROLLER_FOOTSTEPS, _footsteps(4, [], mode=0))
    _run(robot, 2.0)
    np.testing.assert_allclose(
        robot.frame_pose_in_world("LeftSole").translation, [0.6, 0.09, 0.0], atol=1e-5
    )
    np.testing.assert_allclose(
        robot.frame_pose_in_world("RightSole").translation, [0.3, -0.09, 0.0], atol=1e-5
    )


def test_footsteps_out_of_reach_are_refused(robot: KinematicRobot) -> None:
    outcome = robot.command(channels.CONTROLLER_FOOTSTEPS, _footsteps(6, [(0, 1.5, 0.09)]))
    assert not outcome.accepted and "reach" in outcome.reason


def test_hand_pose_ik_reaches_a_reachable_pose(robot: KinematicRobot) -> None:
    start = robot.frame_pose_in_world("LeftPalm")
    target = pin.SE3(
        pin.utils.rpyToMatrix(0.0, -1.2, 0.2), start.translation + np.array([0.25, -0.05, 0.25])
    )
    outcome = robot.command(channels.CONTROLLER_HAND_POSE_TRAJECTORY, _hand_pose(81, 0, target))
    assert outcome.accepted, outcome.reason
    _run(robot, 1.1)
    palm = robot.frame_pose_in_world("LeftPalm")
    assert np.linalg.norm(palm.translation - target.translation) < 0.01
    assert np.linalg.norm(pin.log3(palm.rotation.T @ target.rotation)) < math.radians(3.0)
    tracking = robot.task_tracking("left_arm")
    assert tracking.command_id == 81 and tracking.progress == 1.0 and tracking.linear_error < 0.01


def test_hand_pose_beyond_the_arm_reach_is_refused_and_shown_on_its_task(
    robot: KinematicRobot,
) -> None:
    before = robot.joint_positions
    target = pin.SE3(np.eye(3), np.array([1.5, 0.3, 1.0]))
    outcome = robot.command(channels.CONTROLLER_HAND_POSE_TRAJECTORY, _hand_pose(82, 0, target))
    assert not outcome.accepted and "out of reach" in outcome.reason
    refused = robot.task_tracking("left_arm")
    assert refused.command_id == 82 and not refused.active and refused.progress == 0.0
    assert refused.linear_error > 0.5
    _run(robot, 0.1)
    np.testing.assert_allclose(robot.joint_positions, before, atol=1e-9)


@pytest.mark.slow
def test_hand_pose_the_ik_cannot_reach_ends_closest_with_its_error_shown(
    robot: KinematicRobot,
) -> None:
    chest = robot.frame_pose_in_world("Chest")
    # within the intake's reach from the chest, but behind the back where the arm cannot go
    target = pin.SE3(np.eye(3), chest.translation + np.array([-0.6, 0.0, 0.0]))
    outcome = robot.command(channels.CONTROLLER_HAND_POSE_TRAJECTORY, _hand_pose(83, 0, target))
    assert outcome.accepted, outcome.reason
    _run(robot, 1.1)
    tracking = robot.task_tracking("left_arm")
    assert tracking.command_id == 83 and tracking.progress == 1.0
    assert tracking.linear_error > 0.1


def _nan_neck() -> neck_trajectory_t:
    return _neck(91, math.nan, 0.0)


def _short_neck() -> neck_trajectory_t:
    message = _neck(92, 0.3, 0.0)
    message.pitch = []
    return message


def _wrong_side_arm() -> arm_trajectory_t:
    return _arm(93, 5, [0.0] * 7)


def _short_arm() -> arm_trajectory_t:
    return _arm(94, 0, [0.0] * 6)


def _unknown_frame_hand() -> hand_pose_trajectory_t:
    message = _hand_pose(95, 0, pin.SE3.Identity())
    message.frame_name = "door_pnael"
    return message


def _zero_quaternion_footstep() -> footstep_list_t:
    message = _footsteps(96, [(0, 0.2, 0.09)])
    message.footsteps[0].sole_pose.orientation.w = 0.0
    return message


def _bad_mode_neck() -> neck_trajectory_t:
    return _neck(97, 0.3, 0.0, mode=7)


@pytest.mark.parametrize(
    ("channel", "build"),
    [
        (channels.CONTROLLER_NECK_TRAJECTORY, _nan_neck),
        (channels.CONTROLLER_NECK_TRAJECTORY, _short_neck),
        (channels.CONTROLLER_NECK_TRAJECTORY, _bad_mode_neck),
        (channels.CONTROLLER_ARM_TRAJECTORY, _wrong_side_arm),
        (channels.CONTROLLER_ARM_TRAJECTORY, _short_arm),
        (channels.CONTROLLER_HAND_POSE_TRAJECTORY, _unknown_frame_hand),
        (channels.CONTROLLER_FOOTSTEPS, _zero_quaternion_footstep),
        (channels.CONTROLLER_ARM_TRAJECTORY, _nan_neck),
        ("NOT_A_CHANNEL", _nan_neck),
    ],
)
def test_bad_commands_are_refused_counted_and_change_nothing(
    robot: KinematicRobot, channel: str, build
) -> None:
    _run(robot, 0.1)
    before_joints, before_pelvis = robot.joint_positions, robot.pelvis_pose_in_world
    before_tasks = [(t.command_id, t.progress) for t in robot.task_status_message().tasks]
    outcome = robot.command(channel, build())
    assert not outcome.accepted and outcome.reason
    assert robot.rejected_count == 1
    assert robot.rejections[0].reason == outcome.reason
    _run(robot, 1.0)
    np.testing.assert_allclose(robot.joint_positions, before_joints, atol=1e-12)
    np.testing.assert_allclose(robot.pelvis_pose_in_world.homogeneous, before_pelvis.homogeneous)
    assert [(t.command_id, t.progress) for t in robot.task_status_message().tasks] == before_tasks
    assert robot.controller_status_message().footsteps_remaining == 0


def test_state_message_reports_joint_velocities(robot: KinematicRobot) -> None:
    robot.command(channels.CONTROLLER_NECK_TRAJECTORY, _neck(8, 0.5, 0.0))
    _run(robot, 0.5)
    state = robot.state_message()
    assert state.utime == 500_000
    assert state.velocity[list(state.joint_names).index("neck_yaw")] > 0.5
