"""Executor of the ScrewPrimitiveAction node type."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from behaviors.frames.screw_motion import screw_motion
from behaviors.nodes.motion.screw_primitive_action_state import ScrewPrimitiveActionState
from lcmtypes import channels
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, hold_arm
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import (
    hand_pose_message,
    pose_waypoint,
    resolve_in_world,
)

WAYPOINT_PERIOD_S = 0.1
MINIMUM_DURATION_S = 0.5
PALM_FRAMES = {"LEFT": "LeftPalm", "RIGHT": "RightPalm"}


class ScrewPrimitiveActionExecutor(TrackedCommandExecutor[ScrewPrimitiveActionState]):
    """Moves the palm along a screw in an object's frame: rotation about and travel along an axis.

    The axis is the x axis of ``screwAxisPose`` in ``objectFrameName`` (a lever's pivot, a door's
    hinge), resolved when the action starts; the palm, held rigidly, sweeps that screw from where
    it is, in waypoints every 0.1 s, slowly enough for both velocity limits. The hand-pose
    trajectory goes to the controller and is tracked on the arm's task.
    """

    def __init__(self, state: ScrewPrimitiveActionState) -> None:
        super().__init__(state)
        self.waypoints_in_world: list[pin.SE3] = []

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        side = str(definition.side)
        axis_in_world = resolve_in_world(
            context, definition.screw_axis_pose, str(definition.object_frame_name)
        )
        palm_in_world = context.frames.pose_in_world(PALM_FRAMES[side])
        translation_m = float(definition.translation)
        rotation_rad = math.radians(float(definition.rotation_in_degrees))
        linear_limit = float(definition.max_linear_velocity)
        angular_limit = math.radians(float(definition.max_angular_velocity_in_degrees))
        # the palm's own speed also counts: it sweeps an arc around the axis
        radius_m = float(
            np.linalg.norm(
                np.cross(
                    axis_in_world.rotation[:, 0],
                    palm_in_world.translation - axis_in_world.translation,
                )
            )
        )
        needs = [MINIMUM_DURATION_S]
        for amount, limit in (
            (abs(translation_m) + radius_m * abs(rotation_rad), linear_limit),
            (abs(rotation_rad), angular_limit),
        ):
            if amount > 0:
                if limit <= 0:
                    raise ValueError("a velocity limit of 0 leaves the hand no way to move")
                needs.append(amount / limit)
        duration_s = max(needs)
        count = max(2, math.ceil(duration_s / WAYPOINT_PERIOD_S))
        self.waypoints_in_world = [
            screw_motion(axis_in_world, translation_m, rotation_rad, step / count) * palm_in_world
            for step in range(1, count + 1)
        ]
        message = hand_pose_message(
            side,
            [
                pose_waypoint(duration_s * step / count, pose)
                for step, pose in enumerate(self.waypoints_in_world, start=1)
            ],
        )
        command = (channels.CONTROLLER_HAND_POSE_TRAJECTORY, message)
        self.send(context, command, f"{side.lower()}_arm", duration_s, joint_space=False)

    def hold_command(self, context: ExecutionContext) -> Command:
        definition = self.state.definition
        return hold_arm(str(definition.side), context)
