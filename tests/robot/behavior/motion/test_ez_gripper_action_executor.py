"""Tick-by-tick tests of the EZ gripper executor: aperture, force limit, completion."""

from __future__ import annotations

import math
from typing import Any

import pytest

from behaviors.nodes.motion.ez_gripper_action_definition import EZGripperActionDefinition
from behaviors.nodes.motion.ez_gripper_action_state import EZGripperActionState
from lcmtypes import channels, gripper_command_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.ez_gripper_action_executor import EZGripperActionExecutor
from robot.behavior.motion.trajectory_tracking import MotionCommandError
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.command_api.hand_motion_durations import MIN_EXPECTED_DURATION_S
from robot.command_api.trajectories import MINIMUM_JERK_PEAK_SPEED_RATIO
from tests.robot.behavior.motion.conftest import measure_standing, robot_trajectory_duration_s

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED
FINGERS = ("right_gripper_left_finger", "right_gripper_right_finger")


def gripper(**fields: Any) -> EZGripperActionExecutor:
    definition = EZGripperActionDefinition(name="close", **fields)
    return EZGripperActionExecutor(EZGripperActionState(definition, node_id=7))


def measure(context, aperture_m: float) -> None:
    context.joint_positions.update(dict.fromkeys(FINGERS, aperture_m / 2))


def test_sends_aperture_and_force_limit(context) -> None:
    measure(context, 0.08)
    executor = gripper(aperture=0.02, force_limit=25.0)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_GRIPPER_COMMAND
    assert message.side == gripper_command_t.RIGHT
    assert (message.aperture, message.force_limit) == (0.02, 25.0)
    # both slides close 4 cm, on the robots' minimum-jerk profile at the gripper's speed
    expected_s = MINIMUM_JERK_PEAK_SPEED_RATIO * 0.08 / COMMAND_LIMITS.gripper_speed_m_per_s
    assert executor.state.nominal_execution_duration == pytest.approx(expected_s)


def test_expects_what_the_robots_gripper_trajectory_takes(context) -> None:
    measure_standing(context, FINGERS)
    executor = gripper(aperture=0.07, force_limit=25.0)
    executor.start(context)
    duration_s = robot_trajectory_duration_s("gripper", "right_gripper", context.outbox[0][1])
    assert duration_s > MIN_EXPECTED_DURATION_S
    assert executor.state.nominal_execution_duration == pytest.approx(duration_s)


def test_a_short_motion_is_expected_to_take_the_least_expected_time(context) -> None:
    measure(context, 0.05)
    executor = gripper(aperture=0.051)
    executor.start(context)
    assert executor.state.nominal_execution_duration == MIN_EXPECTED_DURATION_S


def test_succeeds_when_the_task_reports_our_command_done(context, report, tick) -> None:
    executor = gripper(aperture=0.0)
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "right_gripper", command_id, 0.5)
    assert tick(executor, context) == [RUNNING]
    report(context, "right_gripper", command_id, 1.0, 0.03)  # stopped on an object
    assert tick(executor, context) == [SUCCEEDED]


def test_closing_on_an_object_waits_for_the_fingers_to_stop(context, report, tick) -> None:
    measure(context, 0.09)
    executor = gripper(aperture=0.0)
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "right_gripper", command_id, 1.0, 0.03)  # the trajectory has ended
    for aperture_m in (0.07, 0.05, 0.035, 0.026):  # the fingers still closing on the bar
        measure(context, aperture_m)
        assert tick(executor, context) == [RUNNING]
    measure(context, 0.0245)
    outcomes = tick(executor, context, 3)
    assert outcomes[0] is RUNNING and outcomes[-1] is SUCCEEDED


def test_succeeds_when_the_measured_aperture_is_within_5_mm(context, tick) -> None:
    measure(context, 0.08)
    executor = gripper(aperture=0.03)
    executor.start(context)
    measure(context, 0.04)
    assert tick(executor, context) == [RUNNING]
    assert executor.state.measured_aperture == pytest.approx(0.04)
    measure(context, 0.034)
    assert tick(executor, context) == [SUCCEEDED]


def test_fails_on_a_superseding_command(context, report, tick) -> None:
    executor = gripper()
    executor.start(context)
    report(context, "right_gripper", context.outbox[0][1].command_id + 1, 0.0)
    assert tick(executor, context) == [FAILED]


def test_times_out(context, tick) -> None:
    measure(context, 0.08)
    executor = gripper(aperture=0.06)
    executor.start(context)
    measure(context, 0.07)
    limit_s = 3 * executor.state.nominal_execution_duration + 1.0
    outcomes = tick(executor, context, math.ceil(limit_s / 0.1) + 1)
    assert outcomes[-1] is FAILED and outcomes[-3] is RUNNING


def test_preview_queues_nothing(context) -> None:
    context.preview = True
    executor = gripper(aperture=0.01)
    executor.start(context)
    assert context.outbox == [] and executor.message.aperture == 0.01


def test_aperture_beyond_the_stroke_and_the_wrong_side_are_refused(context) -> None:
    with pytest.raises(MotionCommandError, match="outside the gripper's stroke"):
        gripper(aperture=0.2).start(context)
    with pytest.raises(MotionCommandError, match="LEFT hand is a ABILITY_HAND"):
        gripper(side="LEFT").start(context)
