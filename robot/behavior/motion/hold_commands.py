"""Commands that stop a body part where the robot is now: what an interrupted leaf sends."""

from __future__ import annotations

from typing import Any

import pinocchio as pin

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from lcmtypes import (
    arm_trajectory_t,
    channels,
    chest_trajectory_t,
    foot_trajectory_t,
    footstep_list_t,
    neck_trajectory_t,
    pelvis_trajectory_t,
    whole_body_trajectory_t,
)
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import (
    MotionCommandError,
    pose_waypoint,
    robot_description,
)

Command = tuple[str, Any]
"""A channel and the message to send on it."""


def current_joints(group: str, context: ExecutionContext) -> list[float]:
    """The joint positions of a group in the newest robot state [rad].

    Raises:
        MotionCommandError: the state has not come yet, or lacks a joint of the group.
    """
    names = robot_description().joint_group(group)
    missing = [name for name in names if name not in context.joint_positions]
    if missing:
        raise MotionCommandError(
            f"cannot hold the {group} where it is: no robot state of {', '.join(missing)}"
        )
    return [float(context.joint_positions[name]) for name in names]


def hold_neck(context: ExecutionContext) -> Command:
    """A neck trajectory ending now where the neck is."""
    yaw, pitch = current_joints("neck", context)
    message = neck_trajectory_t()
    message.execution_mode = neck_trajectory_t.OVERRIDE
    message.num_waypoints = 1
    message.time_s, message.yaw, message.pitch = [0.0], [yaw], [pitch]
    return channels.CONTROLLER_NECK_TRAJECTORY, message


def hold_arm(side: str, context: ExecutionContext) -> Command:
    """An arm joint trajectory ending now where the arm is (it also ends a hand pose)."""
    positions = current_joints(f"{side.lower()}_arm", context)
    message = arm_trajectory_t()
    message.side = arm_trajectory_t.LEFT if side == "LEFT" else arm_trajectory_t.RIGHT
    message.execution_mode = arm_trajectory_t.OVERRIDE
    message.num_waypoints = 1
    message.time_s = [0.0]
    message.positions = [positions]
    message.velocities = [[0.0] * len(positions)]
    return channels.CONTROLLER_ARM_TRAJECTORY, message


def hold_spine(context: ExecutionContext) -> Command:
    """A spine joint trajectory ending now where the spine is."""
    message = chest_trajectory_t()
    message.execution_mode = chest_trajectory_t.OVERRIDE
    message.mode = chest_trajectory_t.MODE_JOINTS
    message.num_joint_waypoints = 1
    message.joint_time_s = [0.0]
    message.joint_positions = [current_joints("spine", context)]
    return channels.CONTROLLER_CHEST_TRAJECTORY, message


def hold_pelvis(context: ExecutionContext) -> Command:
    """A pelvis pose trajectory ending now where the pelvis is."""
    message = pelvis_trajectory_t()
    message.execution_mode = pelvis_trajectory_t.OVERRIDE
    message.mode = pelvis_trajectory_t.MODE_POSE
    message.frame_name = WORLD_FRAME_NAME
    message.num_waypoints = 1
    message.waypoints = [pose_waypoint(0.0, context.frames.pose_in_world("Pelvis"))]
    return channels.CONTROLLER_PELVIS_TRAJECTORY, message


def foot_command(side: str, sole_in_world: pin.SE3, duration_s: float) -> Command:
    """A foot trajectory to a sole pose in world over a duration, the foot left unloaded."""
    message = foot_trajectory_t()
    message.side = foot_trajectory_t.LEFT if side == "LEFT" else foot_trajectory_t.RIGHT
    message.execution_mode = foot_trajectory_t.OVERRIDE
    message.frame_name = WORLD_FRAME_NAME
    message.num_waypoints = 1
    message.waypoints = [pose_waypoint(duration_s, sole_in_world)]
    message.load_at_end = False
    return channels.CONTROLLER_FOOT_TRAJECTORY, message


def hold_foot(side: str, context: ExecutionContext) -> Command:
    """A foot trajectory ending now where the sole is, the foot left unloaded."""
    return foot_command(side, context.frames.pose_in_world(f"{side.title()}Sole"), 0.0)


def stop_whole_body() -> Command:
    """An empty whole-body trajectory: the replay stops where it is."""
    message = whole_body_trajectory_t()
    message.execution_mode = whole_body_trajectory_t.OVERRIDE
    message.frame_name = WORLD_FRAME_NAME
    message.num_joints = message.num_waypoints = message.num_pelvis_poses = 0
    return channels.CONTROLLER_WHOLE_BODY_TRAJECTORY, message


def stop_walking() -> Command:
    """An empty footstep list (OVERRIDE): the steps not started are dropped; a swing lands."""
    message = footstep_list_t()
    message.execution_mode = footstep_list_t.OVERRIDE
    message.num_footsteps = 0
    message.footsteps = []
    return channels.CONTROLLER_FOOTSTEPS, message


__all__ = [
    "Command",
    "current_joints",
    "foot_command",
    "hold_arm",
    "hold_foot",
    "hold_neck",
    "hold_pelvis",
    "hold_spine",
    "stop_walking",
    "stop_whole_body",
]
