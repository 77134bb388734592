"""BodyPartIntake on its own: what each command queues, and the targets it gives per tick."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import arm_trajectory_t, foot_trajectory_t, neck_trajectory_t
from robot.behavior.motion.trajectory_tracking import hand_pose_message, pose_waypoint
from robot.command_api.body_part_intake import BodyPartIntake
from robot.command_api.command_errors import CommandRejectedError, OutOfReachError
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.model import load_robot_description
from robot.model.robot_frames import RobotFrames

DESCRIPTION = load_robot_description()
FRAMES = RobotFrames(DESCRIPTION)
STANDING = np.array(DESCRIPTION.standing_posture, dtype=float)
PELVIS = pin.SE3(np.eye(3), np.array([0.0, 0.0, DESCRIPTION.standing_pelvis_height_m]))


@pytest.fixture
def intake() -> BodyPartIntake:
    poses = FRAMES.poses_in_world(PELVIS, STANDING)
    commands = BodyPartIntake(DESCRIPTION, poses["MidFeetZUp"].actInv(PELVIS))
    commands.observe(0.0, STANDING, poses)
    return commands


def _neck(yaw: float, mode: int = 0) -> neck_trajectory_t:
    message = neck_trajectory_t()
    message.command_id, message.execution_mode, message.num_waypoints = 1, mode, 1
    message.time_s, message.yaw, message.pitch = [1.0], [yaw], [0.0]
    return message


def _neck_positions(targets) -> np.ndarray:  # noqa: ANN001
    return targets.joint_positions[list(DESCRIPTION.joint_indices("neck"))]


def test_a_queued_command_starts_where_the_one_before_ends(intake: BodyPartIntake) -> None:
    intake.handle("neck", _neck(0.4), walking=False)
    intake.handle("neck", _neck(-0.4, mode=1), walking=False)
    assert _neck_positions(intake.targets(1.0))[0] == pytest.approx(0.4)
    assert _neck_positions(intake.targets(1.5))[0] == pytest.approx(0.0)
    assert _neck_positions(intake.targets(3.0))[0] == pytest.approx(-0.4)
    # finished: the last target holds, with no velocity
    targets = intake.targets(4.0)
    assert _neck_positions(targets)[0] == pytest.approx(-0.4)
    assert not np.any(targets.joint_velocities)


def test_joint_targets_are_clamped_to_the_limits(intake: BodyPartIntake) -> None:
    intake.handle("neck", _neck(50.0), walking=False)
    index = DESCRIPTION.joint_index("neck_yaw")
    assert intake.targets(2.0).joint_positions[index] == DESCRIPTION.position_upper[index]


def test_a_finished_palm_pose_holds_relative_to_the_chest(intake: BodyPartIntake) -> None:
    palm = intake.poses["LeftPalm"]
    goal = pin.SE3(palm.rotation, palm.translation + np.array([0.1, 0.0, 0.1]))
    intake.handle("hand_pose", hand_pose_message("LEFT", [pose_waypoint(1.0, goal)]), False)
    assert intake.targets(2.0).palms["LEFT"].pose.isApprox(goal)
    # the chest turns: the held palm turns with it
    turned = dict(intake.poses)
    chest = intake.poses["Chest"]
    turned["Chest"] = pin.SE3(
        pin.utils.rpyToMatrix(0.0, 0.0, 0.2) @ chest.rotation, chest.translation
    )
    intake.observe(2.5, STANDING, turned)
    held = intake.targets(2.5).palms["LEFT"].pose
    assert held.isApprox(turned["Chest"] * chest.actInv(goal))


def test_an_arm_joint_command_ends_the_palm_pose(intake: BodyPartIntake) -> None:
    palm = intake.poses["LeftPalm"]
    intake.handle("hand_pose", hand_pose_message("LEFT", [pose_waypoint(1.0, palm)]), False)
    arm = arm_trajectory_t()
    arm.side, arm.execution_mode, arm.num_waypoints = 0, 0, 1
    arm.time_s, arm.positions = [0.5], [list(DESCRIPTION.arm_preset("READY", "LEFT"))]
    arm.velocities = [[0.0] * 7]
    intake.handle("arm", arm, walking=False)
    assert "LEFT" not in intake.targets(1.0).palms


def test_a_palm_out_of_reach_names_its_task_and_changes_nothing(intake: BodyPartIntake) -> None:
    far = pin.SE3(np.eye(3), intake.poses["Chest"].translation + np.array([2.0, 0.0, 0.0]))
    with pytest.raises(OutOfReachError, match="out of reach") as refused:
        intake.handle("hand_pose", hand_pose_message("LEFT", [pose_waypoint(1.0, far)]), False)
    assert refused.value.task == "left_arm" and refused.value.target_in_world.isApprox(far)
    assert intake.palm_queues["LEFT"].current() is None


def _foot(pose: pin.SE3, load_at_end: bool) -> foot_trajectory_t:
    message = foot_trajectory_t()
    message.side, message.execution_mode, message.frame_name = 0, 0, "world"
    message.num_waypoints, message.waypoints = 1, [pose_waypoint(0.5, pose)]
    message.load_at_end = load_at_end
    return message


def test_a_foot_lifts_after_the_weight_shift_and_a_loaded_one_lets_go(
    intake: BodyPartIntake,
) -> None:
    sole = intake.poses["LeftSole"]
    up = pin.SE3(sole.rotation, sole.translation + np.array([0.0, 0.0, 0.1]))
    intake.handle("foot", _foot(up, load_at_end=True), walking=False)
    shifting = intake.targets(0.5 * COMMAND_LIMITS.weight_shift_s)
    assert shifting.lifted_foot == "LEFT" and shifting.lifted_foot_target is None
    assert intake.targets(COMMAND_LIMITS.weight_shift_s + 0.25).lifted_foot_target is not None
    done = intake.targets(COMMAND_LIMITS.weight_shift_s + 1.0)
    assert done.lifted_foot is None and intake.lifted is None


def test_foot_commands_are_refused_while_walking(intake: BodyPartIntake) -> None:
    with pytest.raises(CommandRejectedError, match="refused while walking"):
        intake.handle("foot", _foot(intake.poses["LeftSole"], False), walking=True)


def test_clear_stops_everything_where_it_is(intake: BodyPartIntake) -> None:
    intake.handle("neck", _neck(0.4), walking=False)
    partway = _neck_positions(intake.targets(0.5))[0]
    intake.clear()
    assert _neck_positions(intake.targets(2.0))[0] == pytest.approx(partway)
