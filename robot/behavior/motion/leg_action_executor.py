"""Executor of the LegAction node type."""

from __future__ import annotations

from typing import Any

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition
from behaviors.nodes.motion.leg_action_state import LegActionState
from lcmtypes import channels, foot_trajectory_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import TaskTracker, pose_waypoint, resolve_in_world


class LegActionExecutor(ActionExecutor):
    """Resolves the sole pose in its parent frame at trigger and sends it in the world.

    The foot stays unloaded at the end (``load_at_end`` false): a leg action lifts or places
    one foot; walking puts weight back on it. Tracked on task ``left_foot`` or ``right_foot``.
    """

    state: LegActionState

    def __init__(self, state: LegActionState) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        assert isinstance(definition, LegActionDefinition)
        pose_in_world = resolve_in_world(
            context, definition.foot_pose, definition.parent_frame_name
        )
        duration_s = float(definition.trajectory_duration)
        side = str(definition.side)
        message = foot_trajectory_t()
        message.side = foot_trajectory_t.LEFT if side == "LEFT" else foot_trajectory_t.RIGHT
        message.execution_mode = foot_trajectory_t.OVERRIDE
        message.frame_name = WORLD_FRAME_NAME
        message.num_waypoints = 1
        message.waypoints = [pose_waypoint(duration_s, pose_in_world)]
        message.load_at_end = False
        self.message = message
        self.state.nominal_execution_duration = duration_s
        command_id = context.command(channels.CONTROLLER_FOOT_TRAJECTORY, message)
        self.tracker = TaskTracker(f"{side.lower()}_foot", command_id, joint_space=False)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        assert self.tracker is not None
        return self.tracker.update(self.state, context)
