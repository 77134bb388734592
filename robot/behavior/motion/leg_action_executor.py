"""Executor of the LegAction node type."""

from __future__ import annotations

from behaviors.nodes.motion.leg_action_state import LegActionState
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, foot_command, hold_foot
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import resolve_in_world


class LegActionExecutor(TrackedCommandExecutor[LegActionState]):
    """Resolves the sole pose in its parent frame at trigger and sends it in the world.

    The foot stays unloaded at the end (``load_at_end`` false): a leg action lifts or places
    one foot; walking puts weight back on it. Tracked on task ``left_foot`` or ``right_foot``.
    """

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        pose_in_world = resolve_in_world(
            context, definition.foot_pose, definition.parent_frame_name
        )
        duration_s = float(definition.trajectory_duration)
        side = str(definition.side)
        command = foot_command(side, pose_in_world, duration_s)
        self.send(context, command, f"{side.lower()}_foot", duration_s, joint_space=False)

    def hold_command(self, context: ExecutionContext) -> Command:
        definition = self.state.definition
        return hold_foot(str(definition.side), context)
