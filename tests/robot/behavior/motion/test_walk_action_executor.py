"""Walk executor and its footstep planner."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState
from lcmtypes import channels, footstep_list_t, footstep_status_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import MotionCommandError
from robot.behavior.motion.walk_action_executor import (
    FINAL_TRANSFER_S,
    FOOTSTEP_ID_STRIDE,
    WalkActionExecutor,
)
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.command_api.footstep_planner import plan_footsteps
from robot.command_api.walk_plan import plan_walk


def planar(x: float, y: float, yaw_deg: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x, y, 0.0]))


def stance_context(x: float = 0.0, y: float = 0.0, yaw_deg: float = 0.0) -> ExecutionContext:
    context = ExecutionContext()
    mid = planar(x, y, yaw_deg)
    context.frames.add("MidFeetZUp", "World", mid)
    context.frames.add("LeftSole", "World", mid * planar(0.0, 0.1))
    context.frames.add("RightSole", "World", mid * planar(0.0, -0.1))
    return context


def test_steps_respect_the_length_and_turn_limits() -> None:
    steps = plan_footsteps(
        planar(0, 0.1), planar(0, -0.1), [planar(1.0, 0.0, 90.0)], 0.3, math.radians(20)
    )
    previous = {"LEFT": planar(0, 0.1), "RIGHT": planar(0, -0.1)}
    for step in steps:
        old = previous[step.side]
        stride = np.linalg.norm((step.sole_in_world.translation - old.translation)[:2])
        turn = pin.rpy.matrixToRpy(old.rotation.T @ step.sole_in_world.rotation)[2]
        assert stride <= 2 * 0.3 + 0.2 + 1e-9  # a foot passes the other by one stride
        assert abs(turn) <= 2 * math.radians(20) + 1e-9
        previous[step.side] = step.sole_in_world
    assert [step.side for step in steps][:2] == ["LEFT", "RIGHT"]  # turning left: left first
    middle = (previous["LEFT"].translation + previous["RIGHT"].translation) / 2
    np.testing.assert_allclose(middle[:2], [1.0, 0.0], atol=1e-9)
    assert math.degrees(pin.rpy.matrixToRpy(previous["LEFT"].rotation)[2]) == pytest.approx(90)


def test_feet_alternate_and_end_side_by_side() -> None:
    steps = plan_footsteps(planar(0, 0.1), planar(0, -0.1), [planar(1.0, 0.0)], 0.25, 1.0)
    sides = [step.side for step in steps]
    assert all(a != b for a, b in zip(sides, sides[1:]))
    last_two = [step.sole_in_world.translation for step in steps[-2:]]
    np.testing.assert_allclose(abs(last_two[0][1] - last_two[1][1]), 0.2, atol=1e-9)


def run_walk(
    definition: WalkActionDefinition, context: ExecutionContext, arrive: bool = True
) -> tuple[WalkActionExecutor, ActionOutcome]:
    executor = WalkActionExecutor(WalkActionState(definition, 1))
    executor.start(context)
    ((channel, message),) = context.outbox
    assert channel == channels.CONTROLLER_FOOTSTEPS
    for index in range(message.num_footsteps):
        event = footstep_status_t()
        event.status, event.command_id, event.footstep_index = (
            footstep_status_t.COMPLETED,
            message.command_id,
            index,
        )
        context.footstep_events.append(event)
    if arrive:
        context.frames.update("MidFeetZUp", executor.goal_in_world)
    context.now_s = 1.0
    return executor, executor.step(context)


def test_a_walk_succeeds_when_every_step_is_done_and_the_goal_is_reached() -> None:
    definition = WalkActionDefinition(
        parent_frame_name="MidFeetZUp", goal_pose={"x": 1.0, "y": 0.5, "yawInDegrees": 30.0}
    )
    executor, outcome = run_walk(definition, stance_context(2.0, 1.0, 90.0))
    assert outcome is ActionOutcome.SUCCEEDED
    assert executor.state.completed_footsteps == executor.state.total_footsteps > 0
    # the goal was authored in the starting mid-feet frame, so it lies at (2 - 0.5, 1 + 1)
    np.testing.assert_allclose(executor.goal_in_world.translation[:2], [1.5, 2.0], atol=1e-9)


def test_steps_done_far_from_the_goal_fail_after_the_nominal_time() -> None:
    definition = WalkActionDefinition(goal_pose={"x": 1.0})
    executor, outcome = run_walk(definition, stance_context(), arrive=False)
    assert outcome is ActionOutcome.RUNNING
    assert executor.state.position_error == pytest.approx(1.0)
    context = stance_context()
    context.now_s = 1000.0
    assert executor.step(context) is ActionOutcome.FAILED
    assert "from the goal" in executor.state.recent_log_messages[-1]["message"]


def test_manual_footsteps_are_sent_as_authored_in_their_frame() -> None:
    definition = WalkActionDefinition(
        mode="MANUAL_FOOTSTEPS",
        parent_frame_name="MidFeetZUp",
        footsteps=({"side": "LEFT", "x": 0.3, "y": 0.1}, {"side": "RIGHT", "x": 0.3, "y": -0.1}),
    )
    context = stance_context(1.0, 0.0)
    executor, outcome = run_walk(definition, context)
    assert outcome is ActionOutcome.SUCCEEDED
    ((_, message),) = context.outbox
    assert [round(step.sole_pose.position.x, 6) for step in message.footsteps] == [1.3, 1.3]


def test_preview_plans_and_commands_nothing() -> None:
    context = stance_context()
    context.preview = True
    executor = WalkActionExecutor(WalkActionState(WalkActionDefinition(goal_pose={"x": 1.0}), 1))
    executor.start(context)
    assert context.outbox == [] and executor.state.total_footsteps > 0


def test_the_state_carries_the_steps_sent_soles_in_world() -> None:
    context = stance_context(2.0, 1.0, 90.0)
    definition = WalkActionDefinition(goal_pose={"x": 1.0, "y": 0.2, "yawInDegrees": -20.0})
    before = plan_walk(definition, context.frames)  # what an operator previews
    executor, _ = run_walk(definition, context)
    ((_, message),) = context.outbox
    planned = executor.state.planned_footsteps
    assert len(planned) == message.num_footsteps == len(before.steps)
    for record, sent, preview in zip(planned, message.footsteps, before.steps):
        assert record["side"] == ("LEFT" if sent.side == 0 else "RIGHT") == preview.side
        position = sent.sole_pose.position
        assert (record["x"], record["y"], record["z"]) == pytest.approx(
            (position.x, position.y, position.z), abs=1e-3
        )
        np.testing.assert_allclose(preview.sole_in_world.translation, [position.x, position.y, 0.0])
    yaw = math.degrees(pin.rpy.matrixToRpy(executor.plan[-1].sole_in_world.rotation)[2])
    assert planned[-1]["yawInDegrees"] == pytest.approx(yaw, abs=0.01)


def test_an_unknown_goal_frame_raises_with_its_name() -> None:
    executor = WalkActionExecutor(
        WalkActionState(WalkActionDefinition(parent_frame_name="DoorFrame"), 1)
    )
    with pytest.raises(ValueError, match="DoorFrame"):
        executor.start(stance_context())


def test_a_stopped_walk_drops_the_steps_not_started() -> None:
    context = stance_context()
    executor = WalkActionExecutor(WalkActionState(WalkActionDefinition(goal_pose={"x": 1.0}), 1))
    executor.start(context)
    context.outbox.clear()
    executor.stop(context, "deleted from the tree")
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_FOOTSTEPS
    assert message.execution_mode == footstep_list_t.OVERRIDE and message.num_footsteps == 0
    assert executor.state.recent_log_messages[-1]["message"] == "stopped: deleted from the tree"


def test_unset_durations_plan_the_time_the_robots_will_take() -> None:
    context = stance_context()
    definition = WalkActionDefinition(
        goal_pose={"x": 1.0}, swing_duration=0.0, transfer_duration=0.0
    )
    executor = WalkActionExecutor(WalkActionState(definition, 1))
    executor.start(context)
    step_s = COMMAND_LIMITS.swing_duration_s + COMMAND_LIMITS.transfer_duration_s
    expected_s = len(executor.plan) * step_s + FINAL_TRANSFER_S
    assert executor.state.nominal_execution_duration == pytest.approx(expected_s)


def test_a_walk_longer_than_the_footstep_id_stride_is_refused() -> None:
    # ids are command_id * stride + index: one more step would take the next command's first id
    context = stance_context()
    far = {"x": FOOTSTEP_ID_STRIDE * 0.5}
    executor = WalkActionExecutor(WalkActionState(WalkActionDefinition(goal_pose=far), 1))
    with pytest.raises(MotionCommandError, match=f"at most {FOOTSTEP_ID_STRIDE} footsteps"):
        executor.start(context)
    assert context.outbox == []
