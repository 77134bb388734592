"""Tick-by-tick tests of the ability hand executor: presets, targets, completion, wiggle."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from behaviors.nodes.motion.ability_hand_action_definition import AbilityHandActionDefinition
from behaviors.nodes.motion.ability_hand_action_state import AbilityHandActionState
from lcmtypes import channels, dexterous_hand_command_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.ability_hand_action_executor import GRIPS_RAD, AbilityHandActionExecutor
from robot.behavior.motion.trajectory_tracking import MotionCommandError, robot_description
from robot.command_api.hand_motion_durations import MIN_EXPECTED_DURATION_S
from robot.command_api.trajectories import MINIMUM_JERK_PEAK_SPEED_RATIO
from tests.robot.behavior.motion.conftest import measure_standing, robot_trajectory_duration_s

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED
HAND_JOINTS = robot_description().joint_group("left_hand")


def hand(**fields: Any) -> AbilityHandActionExecutor:
    definition = AbilityHandActionDefinition(name="grasp", **fields)
    return AbilityHandActionExecutor(AbilityHandActionState(definition, node_id=6))


def measure(context, positions_rad) -> None:
    context.joint_positions.update(zip(HAND_JOINTS, map(float, positions_rad), strict=True))


def test_preset_sends_six_position_targets_with_speeds_in_radians(context) -> None:
    measure(context, np.zeros(6))
    executor = hand(grip="CLOSE", joint_velocities_in_degrees_per_second=(90.0,) * 6)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_HAND_COMMAND
    assert message.side == dexterous_hand_command_t.LEFT
    assert message.mode == dexterous_hand_command_t.MODE_POSITION
    assert message.positions == pytest.approx(GRIPS_RAD["CLOSE"])
    assert message.velocities == pytest.approx([math.radians(90.0)] * 6)
    # the farthest actuator travels 1.5 rad, peaking at 90 deg/s on a minimum-jerk profile
    assert executor.state.nominal_execution_duration == pytest.approx(
        MINIMUM_JERK_PEAK_SPEED_RATIO * 1.5 / math.radians(90.0)
    )


def test_expects_what_the_robots_hand_trajectory_takes(context) -> None:
    measure_standing(context, HAND_JOINTS)
    executor = hand(grip="PINCH", joint_velocities_in_degrees_per_second=(60.0,) * 6)
    executor.start(context)
    duration_s = robot_trajectory_duration_s("hand", "left_hand", context.outbox[0][1])
    assert duration_s > MIN_EXPECTED_DURATION_S
    assert executor.state.nominal_execution_duration == pytest.approx(duration_s)


def test_joint_targets_are_converted_and_limits_refused(context) -> None:
    targets_deg = (10.0, 20.0, 30.0, 40.0, 50.0, -60.0)
    executor = hand(mode="JOINT_TARGETS", joint_targets_in_degrees=targets_deg)
    executor.start(context)
    assert context.outbox[0][1].positions == pytest.approx(np.radians(targets_deg))
    bad = hand(mode="JOINT_TARGETS", joint_targets_in_degrees=(0, 0, 0, 0, 0, 30.0))
    with pytest.raises(MotionCommandError, match="left_thumb_rotator"):
        bad.start(context)


def test_tolerance_completion_from_measured_joints(context, tick) -> None:
    measure(context, np.zeros(6))
    executor = hand(grip="CLOSE", tolerance_in_degrees=5.0)
    executor.start(context)
    target = np.array(GRIPS_RAD["CLOSE"])
    measure(context, target * 0.5)
    assert tick(executor, context) == [RUNNING]
    assert executor.state.joint_error == pytest.approx(math.degrees(0.75))
    measure(context, target - math.radians(3.0))
    assert tick(executor, context) == [SUCCEEDED]


def test_cumulative_motion_completion(context, tick) -> None:
    measure(context, np.zeros(6))
    executor = hand(grip="CLOSE", completion="CUMULATIVE_MOTION", cumulative_motion_in_degrees=60)
    executor.start(context)
    measure(context, [math.radians(5.0)] * 4 + [0.0, 0.0])  # 20 deg in all
    assert tick(executor, context) == [RUNNING]
    assert executor.state.cumulative_motion == pytest.approx(20.0)
    measure(context, [math.radians(16.0)] * 4 + [0.0, 0.0])  # 44 deg more
    assert tick(executor, context) == [SUCCEEDED]


def test_wait_completion(context, tick) -> None:
    executor = hand(completion="WAIT", wait_duration=0.5)
    executor.start(context)
    assert executor.state.nominal_execution_duration == 0.5
    assert tick(executor, context, 5) == [RUNNING] * 4 + [SUCCEEDED]


def test_wiggles_open_then_closes_when_stalled_for_a_second(context, tick) -> None:
    measure(context, np.zeros(6))
    executor = hand(grip="CLOSE")
    executor.start(context)
    measure(context, np.full(6, 0.3) * [1, 1, 1, 1, 1, -1])  # on an object, then stuck
    tick(executor, context, 10)
    assert len(context.outbox) == 1
    tick(executor, context, 2)
    assert len(context.outbox) == 2
    assert "wiggling" in executor.state.recent_log_messages[-1]["message"]
    opened = np.array(context.outbox[1][1].positions)
    assert opened == pytest.approx(
        np.array(GRIPS_RAD["CLOSE"]) - np.radians(10.0) * np.sign(GRIPS_RAD["CLOSE"])
    )
    tick(executor, context, 4)
    assert len(context.outbox) == 3
    assert context.outbox[2][1].positions == pytest.approx(GRIPS_RAD["CLOSE"])


def test_our_own_wiggle_commands_do_not_supersede_us(context, report, tick) -> None:
    measure(context, np.zeros(6))
    executor = hand(grip="CLOSE")
    executor.start(context)
    first_id = context.outbox[0][1].command_id
    report(context, "left_hand", first_id, 0.5)
    assert set(tick(executor, context, 12)) == {RUNNING}
    report(context, "left_hand", context.outbox[-1][1].command_id, 0.5)
    assert set(tick(executor, context, 3)) == {RUNNING}


def test_fails_on_a_superseding_command(context, report, tick) -> None:
    executor = hand(grip="OPEN")
    executor.start(context)
    report(context, "left_hand", context.outbox[0][1].command_id + 1, 0.0)
    assert tick(executor, context) == [FAILED]


def test_times_out(context, tick) -> None:
    measure(context, np.zeros(6))
    executor = hand(grip="CLOSE", wiggle_on_stall=False)
    executor.start(context)
    limit_s = 3 * executor.state.nominal_execution_duration + 1.0
    outcomes = tick(executor, context, math.ceil(limit_s / 0.1) + 1)
    assert outcomes[-1] is FAILED and outcomes[-3] is RUNNING


def test_preview_queues_nothing(context) -> None:
    context.preview = True
    executor = hand(grip="PINCH")
    executor.start(context)
    assert context.outbox == [] and executor.message.positions == pytest.approx(GRIPS_RAD["PINCH"])


def test_the_gripper_side_is_refused(context) -> None:
    with pytest.raises(MotionCommandError, match="RIGHT hand is a EZ_GRIPPER"):
        hand(side="RIGHT").start(context)


def test_nan_measured_joint_raises(context, tick) -> None:
    executor = hand(grip="CLOSE")
    executor.start(context)
    measure(context, [float("nan")] + [0.0] * 5)
    with pytest.raises(MotionCommandError, match="must be finite"):
        tick(executor, context)
