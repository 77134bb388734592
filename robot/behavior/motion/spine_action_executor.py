"""Executor of the SpineAction node type."""

from __future__ import annotations

from typing import Any

from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition
from behaviors.nodes.motion.spine_action_state import SpineActionState
from lcmtypes import channels, chest_trajectory_t, so3_waypoint_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import (
    TaskTracker,
    authored_pose,
    joint_targets_rad,
    pose_message,
)

SPINE_TASK = "spine"


class SpineActionExecutor(ActionExecutor):
    """Moves the torso by spine joint angles or by a chest orientation in a named frame.

    JOINT_ANGLES sends MODE_JOINTS (out-of-range angles are refused); CHEST_POSE sends
    MODE_ORIENTATION with the chest orientation relative to ``chestParentFrameName``, which must
    exist in the frame tree (the controller tracks it in that frame, so it follows the frame).
    The pose's position is not used. ``holdPoseAfter`` is noted in the log: the controller keeps
    the last chest target until another command replaces it.
    """

    state: SpineActionState

    def __init__(self, state: SpineActionState) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        assert isinstance(definition, SpineActionDefinition)
        duration_s = float(definition.trajectory_duration)
        message = chest_trajectory_t()
        message.execution_mode = chest_trajectory_t.OVERRIDE
        joint_space = definition.mode == "JOINT_ANGLES"
        if joint_space:
            targets_rad = joint_targets_rad(
                "spine", definition.joint_angles_in_degrees, "jointAnglesInDegrees"
            )
            message.mode = chest_trajectory_t.MODE_JOINTS
            message.num_joint_waypoints = 1
            message.joint_time_s = [duration_s]
            message.joint_positions = [[float(v) for v in targets_rad]]
        else:
            frame_name = str(definition.chest_parent_frame_name)
            context.frames.frame(frame_name)  # raises UnknownFrameError naming it
            waypoint = so3_waypoint_t()
            waypoint.time_s = duration_s
            waypoint.orientation = pose_message(
                authored_pose(definition.chest_pose).to_se3()
            ).orientation
            message.mode = chest_trajectory_t.MODE_ORIENTATION
            message.frame_name = frame_name
            message.num_orientation_waypoints = 1
            message.orientation_waypoints = [waypoint]
        self.message = message
        self.state.nominal_execution_duration = duration_s
        command_id = context.command(channels.CONTROLLER_CHEST_TRAJECTORY, message)
        self.tracker = TaskTracker(SPINE_TASK, command_id, joint_space=joint_space)
        if definition.hold_pose_after:
            target = "joint angles" if joint_space else f"chest pose in {message.frame_name}"
            self.state.log("INFO", f"holding the {target} after completion", context.now_s)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        assert self.tracker is not None
        return self.tracker.update(self.state, context)
