"""Tick-by-tick tests of the neck executor against a scripted controller status."""

from __future__ import annotations

import math
from typing import Any

import pytest

from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.nodes.motion.neck_action_state import NeckActionState
from lcmtypes import channels
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.neck_action_executor import NeckActionExecutor
from robot.behavior.motion.trajectory_tracking import MotionCommandError

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED


def neck(**fields: Any) -> NeckActionExecutor:
    definition = NeckActionDefinition(name="look", **fields)
    return NeckActionExecutor(NeckActionState(definition, node_id=1))


def test_trigger_sends_yaw_and_pitch_in_radians_over_the_duration(context) -> None:
    executor = neck(yaw_in_degrees=30.0, pitch_in_degrees=-10.0, trajectory_duration=1.2)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_NECK_TRAJECTORY
    assert message.num_waypoints == 1
    assert message.time_s == [1.2]
    assert message.yaw == pytest.approx([math.radians(30.0)])
    assert message.pitch == pytest.approx([math.radians(-10.0)])
    assert message.command_id > 0
    assert executor.state.nominal_execution_duration == 1.2


def test_runs_until_the_task_reports_our_command_done_then_succeeds(context, report, tick) -> None:
    executor = neck(yaw_in_degrees=20.0)
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    assert tick(executor, context, 2) == [RUNNING, RUNNING]  # no status yet
    report(context, "neck", command_id - 1, 1.0)  # the previous command, not ours yet
    assert tick(executor, context) == [RUNNING]
    report(context, "neck", command_id, 0.5, angular_error_rad=math.radians(8.0))
    assert tick(executor, context) == [RUNNING]
    assert executor.state.joint_error == pytest.approx(8.0)
    report(context, "neck", command_id, 1.0, angular_error_rad=math.radians(1.0))
    assert tick(executor, context) == [SUCCEEDED]
    assert executor.state.joint_error == pytest.approx(1.0)


def test_done_but_out_of_tolerance_keeps_running(context, report, tick) -> None:
    executor = neck(yaw_in_degrees=20.0)
    executor.start(context)
    report(context, "neck", context.outbox[0][1].command_id, 1.0, angular_error_rad=0.5)
    assert tick(executor, context) == [RUNNING]


def test_fails_when_another_command_supersedes_ours(context, report, tick) -> None:
    executor = neck(yaw_in_degrees=20.0)
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "neck", command_id, 0.3)
    assert tick(executor, context) == [RUNNING]
    report(context, "neck", command_id + 5, 0.1)
    assert tick(executor, context) == [FAILED]
    assert "superseded by command" in executor.state.recent_log_messages[-1]["message"]


def test_times_out_at_three_times_the_duration_plus_grace(context, report, tick) -> None:
    executor = neck(yaw_in_degrees=20.0, trajectory_duration=1.0)
    executor.start(context)
    report(context, "neck", context.outbox[0][1].command_id, 0.5)
    outcomes = tick(executor, context, 41)
    assert outcomes[-1] is FAILED and set(outcomes[:39]) == {RUNNING}
    assert "timed out" in executor.state.recent_log_messages[-1]["message"]


def test_preview_computes_the_trajectory_and_queues_nothing(context) -> None:
    context.preview = True
    executor = neck(yaw_in_degrees=20.0)
    executor.start(context)
    assert context.outbox == []
    assert executor.message.yaw == pytest.approx([math.radians(20.0)])


def test_out_of_range_target_is_refused_naming_the_joint(context) -> None:
    executor = neck(yaw_in_degrees=120.0)
    with pytest.raises(MotionCommandError, match="neck_yaw target 120.0 deg is outside"):
        executor.start(context)
    assert context.outbox == []
