"""Executor of the SpineAction node type."""

from __future__ import annotations

from behaviors.frames.pose3d import Pose3D
from behaviors.nodes.motion.spine_action_state import SpineActionState
from lcmtypes import channels, chest_trajectory_t, so3_waypoint_t
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, hold_spine
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import (
    joint_targets_rad,
    pose_message,
)

SPINE_TASK = "spine"


class SpineActionExecutor(TrackedCommandExecutor[SpineActionState]):
    """Moves the torso by spine joint angles or by a chest orientation in a named frame.

    JOINT_ANGLES sends MODE_JOINTS (out-of-range angles are refused); CHEST_POSE sends
    MODE_ORIENTATION with the chest orientation relative to ``chestParentFrameName``, which must
    exist in the frame tree (the controller tracks it in that frame, so it follows the frame).
    The pose's position is not used. ``holdPoseAfter`` is noted in the log: the controller keeps
    the last chest target until another command replaces it.
    """

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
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
                Pose3D.from_record(definition.chest_pose).to_se3()
            ).orientation
            message.mode = chest_trajectory_t.MODE_ORIENTATION
            message.frame_name = frame_name
            message.num_orientation_waypoints = 1
            message.orientation_waypoints = [waypoint]
        command = (channels.CONTROLLER_CHEST_TRAJECTORY, message)
        self.send(context, command, SPINE_TASK, duration_s, joint_space=joint_space)
        if definition.hold_pose_after:
            target = "joint angles" if joint_space else f"chest pose in {message.frame_name}"
            self.state.log("INFO", f"holding the {target} after completion", context.now_s)

    def hold_command(self, context: ExecutionContext) -> Command:
        return hold_spine(context)
