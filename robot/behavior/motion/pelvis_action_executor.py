"""Executor of the PelvisAction node type."""

from __future__ import annotations

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from behaviors.nodes.motion.pelvis_action_state import PelvisActionState
from lcmtypes import channels, pelvis_trajectory_t
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, hold_pelvis
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import pose_waypoint, resolve_in_world

PELVIS_TASK = "pelvis"


class PelvisActionExecutor(TrackedCommandExecutor[PelvisActionState]):
    """Resolves the pelvis pose in its parent frame at trigger and sends it in the world.

    Resolving at trigger time makes the target follow the frame (e.g. MidFeetZUp) as it is when
    the action starts; the command is a full pose (MODE_POSE) in ``World``.
    """

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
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
        command = (channels.CONTROLLER_PELVIS_TRAJECTORY, message)
        self.send(context, command, PELVIS_TASK, duration_s, joint_space=False)

    def hold_command(self, context: ExecutionContext) -> Command:
        return hold_pelvis(context)
