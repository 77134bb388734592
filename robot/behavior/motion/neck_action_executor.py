"""Executor of the NeckAction node type."""

from __future__ import annotations

from behaviors.nodes.motion.neck_action_state import NeckActionState
from lcmtypes import channels, neck_trajectory_t
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, hold_neck
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import joint_targets_rad

NECK_TASK = "neck"


class NeckActionExecutor(TrackedCommandExecutor[NeckActionState]):
    """Sends the neck's yaw and pitch as a one-waypoint trajectory and tracks task ``neck``.

    Targets outside the neck's joint limits are refused (the node fails naming the joint).
    """

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        yaw_rad, pitch_rad = joint_targets_rad(
            "neck", (definition.yaw_in_degrees, definition.pitch_in_degrees), "neck yaw, pitch"
        )
        duration_s = float(definition.trajectory_duration)
        message = neck_trajectory_t()
        message.execution_mode = neck_trajectory_t.OVERRIDE
        message.num_waypoints = 1
        message.time_s = [duration_s]
        message.yaw = [float(yaw_rad)]
        message.pitch = [float(pitch_rad)]
        command = (channels.CONTROLLER_NECK_TRAJECTORY, message)
        self.send(context, command, NECK_TASK, duration_s, joint_space=True)

    def hold_command(self, context: ExecutionContext) -> Command:
        return hold_neck(context)
