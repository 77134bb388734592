"""Executor of the ArmAction node type."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.arm_action_state import ArmActionState
from lcmtypes import arm_trajectory_t, channels
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, hold_arm
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import (
    check_joint_targets,
    hand_pose_message,
    joint_targets_rad,
    pose_waypoint,
    resolve_in_world,
    robot_description,
)


class ArmActionExecutor(TrackedCommandExecutor[ArmActionState]):
    """Moves one arm to a joint preset, to joint angles, or its palm to a pose in a frame.

    JOINT_PRESET and JOINT_ANGLES send an ``arm_trajectory_t`` (targets outside the joint limits
    are refused); HAND_POSE resolves the palm pose in its parent frame at trigger time into the
    world and sends a ``hand_pose_trajectory_t`` there, leaving inverse kinematics to the
    controller; ``commandMode`` is logged for it. Both are tracked on task ``left_arm`` or
    ``right_arm``, the pose against the definition's position and orientation tolerances.
    """

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        side = str(definition.side)
        group = f"{side.lower()}_arm"
        duration_s = float(definition.trajectory_duration)
        mode = definition.mode
        if mode == "HAND_POSE":
            channel, message = self._hand_pose_message(definition, context, side, duration_s)
        else:
            if mode == "JOINT_PRESET":
                preset = str(definition.preset)
                targets_rad = check_joint_targets(
                    group, robot_description().arm_preset(preset, side), f"preset {preset}"
                )
            else:
                targets_rad = joint_targets_rad(
                    group, definition.joint_angles_in_degrees, "jointAnglesInDegrees"
                )
            channel, message = channels.CONTROLLER_ARM_TRAJECTORY, arm_trajectory_t()
            message.side = arm_trajectory_t.LEFT if side == "LEFT" else arm_trajectory_t.RIGHT
            message.execution_mode = arm_trajectory_t.OVERRIDE
            message.num_waypoints = 1
            message.time_s = [duration_s]
            message.positions = [[float(v) for v in targets_rad]]
            message.velocities = [[0.0] * len(targets_rad)]
        self.send(
            context,
            (channel, message),
            group,
            duration_s,
            joint_space=mode != "HAND_POSE",
            position_tolerance_m=(
                float(definition.position_tolerance) if mode == "HAND_POSE" else math.inf
            ),
            angular_tolerance_rad=(
                math.radians(definition.orientation_tolerance_in_degrees)
                if mode == "HAND_POSE"
                else None
            ),
        )

    def _hand_pose_message(
        self,
        definition: ArmActionDefinition,
        context: ExecutionContext,
        side: str,
        duration_s: float,
    ) -> tuple[str, Any]:
        palm_in_world = resolve_in_world(
            context, definition.palm_pose, definition.palm_parent_frame_name
        )
        message = hand_pose_message(side, [pose_waypoint(duration_s, palm_in_world)])
        position_m = np.round(palm_in_world.translation, 3).tolist()
        self.state.log(
            "INFO",
            f"palm target {position_m} m in {WORLD_FRAME_NAME}, {definition.command_mode} IK "
            "by the controller",
            context.now_s,
        )
        return channels.CONTROLLER_HAND_POSE_TRAJECTORY, message

    def hold_command(self, context: ExecutionContext) -> Command:
        definition = self.state.definition
        return hold_arm(str(definition.side), context)
