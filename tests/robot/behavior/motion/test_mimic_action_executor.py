"""Mimic: recordings anchored to the mid-feet frame, replayed from another stance, and exit."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from behaviors.nodes.motion.mimic_action_definition import MimicActionDefinition
from behaviors.nodes.motion.mimic_action_state import MimicActionState
from lcmtypes import channels, task_tracking_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.mimic_action_executor import MimicActionExecutor
from robot.behavior.motion.mimic_recording import MimicRecorder, MimicRecording


def planar(x: float, y: float, yaw_deg: float = 0.0, z: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x, y, z]))


def recorded(tmp_path: Path) -> Path:
    recorder = MimicRecorder()
    mid_feet = planar(5.0, 5.0, 90.0)  # where the robot stood while recording
    for step in range(5):
        recorder.add(
            step * 0.5,
            {"neck_yaw": 0.1 * step, "left_elbow": 0.2},
            mid_feet * planar(0.0, 0.0, z=0.9 - 0.02 * step),
            mid_feet,
        )
    path = tmp_path / "nod.json"
    recorder.recording().save(path)
    return path


def test_a_recording_round_trips_through_its_file(tmp_path: Path) -> None:
    recording = MimicRecording.load(recorded(tmp_path))
    assert recording.joint_names == ("neck_yaw", "left_elbow")
    assert recording.times_s == (0.0, 0.5, 1.0, 1.5, 2.0)
    np.testing.assert_allclose(
        recording.pelvis_in_mid_feet[-1].translation, [0, 0, 0.82], atol=1e-6
    )


def test_a_bad_recording_file_is_refused_with_its_name(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text('{"format": "mimic-recording-1", "timeS": [0.0]}')
    with pytest.raises(ValueError, match="bad.json"):
        MimicRecording.load(path)


def test_replay_is_aligned_to_the_current_stance_and_sped_up(tmp_path: Path) -> None:
    path = recorded(tmp_path)
    context = ExecutionContext()
    context.frames.add("MidFeetZUp", "World", planar(1.0, 0.0, 0.0))
    definition = MimicActionDefinition(mode="REPLAY", trajectory_file=str(path), playback_speed=2.0)
    executor = MimicActionExecutor(MimicActionState(definition, 1))
    executor.start(context)
    ((channel, message),) = context.outbox
    assert channel == channels.CONTROLLER_WHOLE_BODY_TRAJECTORY
    assert message.time_s == [0.0, 0.25, 0.5, 0.75, 1.0]
    last = message.pelvis_poses[-1].position
    assert (last.x, last.y) == pytest.approx((1.0, 0.0)) and last.z == pytest.approx(0.82)
    task = task_tracking_t()
    task.task_name, task.command_id, task.progress = "whole_body", message.command_id, 1.0
    context.task_status = {"whole_body": task}
    context.now_s = 1.0
    assert executor.step(context) is ActionOutcome.SUCCEEDED
    assert executor.state.replay_fraction == 1.0


def test_exit_sends_an_empty_trajectory_and_completes(tmp_path: Path) -> None:
    context = ExecutionContext()
    executor = MimicActionExecutor(MimicActionState(MimicActionDefinition(mode="EXIT"), 1))
    executor.start(context)
    ((channel, message),) = context.outbox
    assert channel == channels.CONTROLLER_WHOLE_BODY_TRAJECTORY and message.num_waypoints == 0
    assert executor.step(context) is ActionOutcome.SUCCEEDED


def test_replay_without_a_file_says_how_to_make_one() -> None:
    context = ExecutionContext()
    context.frames.add("MidFeetZUp", "World", planar(0.0, 0.0))
    executor = MimicActionExecutor(MimicActionState(MimicActionDefinition(mode="REPLAY"), 1))
    with pytest.raises(ValueError, match="mimic-record"):
        executor.start(context)
