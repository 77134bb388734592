"""Executor of the MimicAction node type."""

from __future__ import annotations

from pathlib import Path

from behaviors.io.behavior_library import DEFAULT_LIBRARY
from behaviors.nodes.motion.mimic_action_state import MimicActionState
from lcmtypes import channels, whole_body_trajectory_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command, stop_whole_body
from robot.behavior.motion.mimic_recording import MimicRecording
from robot.behavior.motion.tracked_command_executor import TrackedCommandExecutor
from robot.behavior.motion.trajectory_tracking import pose_message

TASK = "whole_body"


class MimicActionExecutor(TrackedCommandExecutor[MimicActionState]):
    """Replays a recorded whole-body motion aligned to where the robot stands, or ends a replay.

    REPLAY loads ``trajectoryFile`` (relative to the behavior library, or a path), re-expresses
    its pelvis poses from the recording's starting mid-feet frame in today's ``MidFeetZUp``, and
    sends the joints and pelvis as one whole-body trajectory at ``playbackSpeed``; it is tracked
    on the controller's ``whole_body`` task. EXIT sends an empty trajectory, which ends any replay
    and leaves the robot holding where it is.
    """

    def __init__(self, state: MimicActionState, library: Path = DEFAULT_LIBRARY) -> None:
        super().__init__(state)
        self.library = library

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        message = whole_body_trajectory_t()
        message.execution_mode = whole_body_trajectory_t.OVERRIDE
        message.frame_name = "World"
        self.tracker = None
        if definition.mode == "EXIT":
            message.num_joints = message.num_waypoints = message.num_pelvis_poses = 0
            context.command(channels.CONTROLLER_WHOLE_BODY_TRAJECTORY, message)
            return
        name = str(definition.trajectory_file)
        if not name:
            raise ValueError("REPLAY needs a trajectoryFile (write one with bin/mimic-record)")
        path = Path(name) if Path(name).is_absolute() else self.library / name
        recording = MimicRecording.load(path)
        speed = float(definition.playback_speed)
        mid_feet = context.frames.pose_in_world("MidFeetZUp")
        message.joint_names = list(recording.joint_names)
        message.num_joints = len(recording.joint_names)
        message.time_s = [time_s / speed for time_s in recording.times_s]
        message.positions = [list(row) for row in recording.positions_rad]
        message.num_waypoints = len(recording.times_s)
        message.pelvis_poses = [
            pose_message(mid_feet * pose) for pose in recording.pelvis_in_mid_feet
        ]
        message.num_pelvis_poses = len(message.pelvis_poses)
        command = (channels.CONTROLLER_WHOLE_BODY_TRAJECTORY, message)
        self.send(context, command, TASK, message.time_s[-1], joint_space=True)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        if self.tracker is None:
            return ActionOutcome.SUCCEEDED
        task = context.task_status.get(TASK)
        if task is not None and task.command_id == self.tracker.command_id:
            self.state.replay_fraction = min(1.0, max(0.0, float(task.progress)))
        return self.tracker.update(self.state, context)

    def hold_command(self, context: ExecutionContext) -> Command:
        return stop_whole_body()
