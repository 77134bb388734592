"""Tick-by-tick tests of the spine executor: joint angles, chest pose in a frame, hold."""

from __future__ import annotations

import math
from typing import Any

import pinocchio as pin
import pytest

from behaviors.frames.frame_errors import UnknownFrameError
from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition
from behaviors.nodes.motion.spine_action_state import SpineActionState
from lcmtypes import channels, chest_trajectory_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.spine_action_executor import SpineActionExecutor
from robot.behavior.motion.trajectory_tracking import MotionCommandError

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED


def spine(**fields: Any) -> SpineActionExecutor:
    definition = SpineActionDefinition(name="lean", **fields)
    return SpineActionExecutor(SpineActionState(definition, node_id=2))


def test_joint_angles_go_as_one_joint_waypoint_in_radians(context) -> None:
    executor = spine(joint_angles_in_degrees=(10.0, 20.0, -5.0), trajectory_duration=1.5)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_CHEST_TRAJECTORY
    assert message.mode == chest_trajectory_t.MODE_JOINTS
    assert message.joint_time_s == [1.5]
    assert message.joint_positions[0] == pytest.approx([math.radians(v) for v in (10, 20, -5)])
    assert executor.state.nominal_execution_duration == 1.5


def test_chest_pose_goes_as_an_orientation_in_the_named_frame(context) -> None:
    pose = POSE.default(pitchInDegrees=15.0, yawInDegrees=-20.0)
    executor = spine(mode="CHEST_POSE", chest_parent_frame_name="MidFeetZUp", chest_pose=pose)
    executor.start(context)
    message = context.outbox[0][1]
    assert message.mode == chest_trajectory_t.MODE_ORIENTATION
    assert message.frame_name == "MidFeetZUp"
    [waypoint] = message.orientation_waypoints
    quaternion = waypoint.orientation
    rotation = pin.Quaternion(quaternion.w, quaternion.x, quaternion.y, quaternion.z).matrix()
    expected = pin.rpy.rpyToMatrix(0.0, math.radians(15.0), math.radians(-20.0))
    assert rotation == pytest.approx(expected, abs=1e-9)


def test_hold_pose_after_is_noted_in_the_log(context) -> None:
    executor = spine(hold_pose_after=True)
    executor.start(context)
    assert "holding the joint angles" in executor.state.recent_log_messages[-1]["message"]


def test_succeeds_on_our_command_done_and_copies_the_pose_errors(context, report, tick) -> None:
    executor = spine(mode="CHEST_POSE")
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "spine", command_id, 0.6, 0.01, math.radians(4.0))
    assert tick(executor, context) == [RUNNING]
    assert executor.state.orientation_error == pytest.approx(4.0)
    assert executor.state.position_error == pytest.approx(0.01)
    report(context, "spine", command_id, 1.0, 0.0, math.radians(2.0))
    assert tick(executor, context) == [SUCCEEDED]


def test_fails_on_a_superseding_command(context, report, tick) -> None:
    executor = spine()
    executor.start(context)
    report(context, "spine", context.outbox[0][1].command_id + 1, 0.0)
    assert tick(executor, context) == [FAILED]


def test_times_out(context, report, tick) -> None:
    executor = spine(trajectory_duration=0.5)
    executor.start(context)
    report(context, "spine", context.outbox[0][1].command_id, 0.9)
    assert tick(executor, context, 26)[-1] is FAILED


def test_preview_queues_nothing(context) -> None:
    context.preview = True
    executor = spine(mode="CHEST_POSE")
    executor.start(context)
    assert context.outbox == [] and executor.message.frame_name == "PelvisZUp"


def test_unknown_frame_raises_naming_it(context) -> None:
    executor = spine(mode="CHEST_POSE", chest_parent_frame_name="Chset")
    with pytest.raises(UnknownFrameError, match="'Chset'"):
        executor.start(context)


def test_out_of_range_joint_angle_is_refused(context) -> None:
    with pytest.raises(MotionCommandError, match="spine_roll"):
        spine(joint_angles_in_degrees=(0.0, 0.0, 40.0)).start(context)
