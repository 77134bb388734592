"""Executor of the NeckAction node type."""

from __future__ import annotations

from typing import Any

from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.nodes.motion.neck_action_state import NeckActionState
from lcmtypes import channels, neck_trajectory_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import TaskTracker, joint_targets_rad

NECK_TASK = "neck"


class NeckActionExecutor(ActionExecutor):
    """Sends the neck's yaw and pitch as a one-waypoint trajectory and tracks task ``neck``.

    Targets outside the neck's joint limits are refused (the node fails naming the joint).
    """

    state: NeckActionState

    def __init__(self, state: NeckActionState) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        assert isinstance(definition, NeckActionDefinition)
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
        self.message = message
        self.state.nominal_execution_duration = duration_s
        command_id = context.command(channels.CONTROLLER_NECK_TRAJECTORY, message)
        self.tracker = TaskTracker(NECK_TASK, command_id, joint_space=True)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        assert self.tracker is not None
        return self.tracker.update(self.state, context)
