"""Executor of the PelvisAction node type."""

from __future__ import annotations

from typing import Any

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.nodes.motion.pelvis_action_state import PelvisActionState
from lcmtypes import channels, pelvis_trajectory_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import TaskTracker, pose_waypoint, resolve_in_world

PELVIS_TASK = "pelvis"


class PelvisActionExecutor(ActionExecutor):
    """Resolves the pelvis pose in its parent frame at trigger and sends it in the world.

    Resolving at trigger time makes the target follow the frame (e.g. MidFeetZUp) as it is when
    the action starts; the command is a full pose (MODE_POSE) in ``World``.
    """

    state: PelvisActionState

    def __init__(self, state: PelvisActionState) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        assert isinstance(definition, PelvisActionDefinition)
        pose_in_world = resolve_in_world(
            context, definition.pelvis_pose, definition.parent_frame_name
        )
        duration_s = float(definition.trajectory_duration)
        message = pelvis_trajectory_t()
        message.execution_mode = pelvis_trajectory_t.OVERRIDE
        message.mode = pelvis_trajectory_t.MODE_POSE
        message.frame_name = WORLD_FRAME_NAME
        message.num_waypoints = 1
        message.waypoints = [pose_waypoint(duration_s, pose_in_world)]
        self.message = message
        self.state.nominal_execution_duration = duration_s
        command_id = context.command(channels.CONTROLLER_PELVIS_TRAJECTORY, message)
        self.tracker = TaskTracker(PELVIS_TASK, command_id, joint_space=False)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        assert self.tracker is not None
        return self.tracker.update(self.state, context)
