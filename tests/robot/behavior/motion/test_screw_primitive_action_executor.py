"""Screw primitive: the palm sweeps a screw about an axis in an object's frame."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from behaviors.nodes.motion.screw_primitive_action_definition import (
    ScrewPrimitiveActionDefinition,
)
from behaviors.nodes.motion.screw_primitive_action_state import ScrewPrimitiveActionState
from lcmtypes import channels, task_tracking_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.screw_primitive_action_executor import ScrewPrimitiveActionExecutor


def context_with_lever() -> ExecutionContext:
    context = ExecutionContext()
    context.frames.add("Lever", "World", pin.SE3(np.eye(3), np.array([0.5, 0.0, 1.0])))
    context.frames.add("LeftPalm", "World", pin.SE3(np.eye(3), np.array([0.5, 0.2, 1.0])))
    return context


def turn(rotation_deg: float = 90.0, translation_m: float = 0.0) -> ScrewPrimitiveActionExecutor:
    definition = ScrewPrimitiveActionDefinition(
        side="LEFT",
        object_frame_name="Lever",
        screw_axis_pose={"pitchInDegrees": -90.0},  # the axis (its x) points up
        rotation_in_degrees=rotation_deg,
        translation=translation_m,
        max_linear_velocity=0.1,
        max_angular_velocity_in_degrees=30.0,
    )
    return ScrewPrimitiveActionExecutor(ScrewPrimitiveActionState(definition, 1))


def test_the_palm_ends_rotated_about_the_axis_and_keeps_its_distance() -> None:
    context = context_with_lever()
    executor = turn(90.0)
    executor.start(context)
    end = executor.waypoints_in_world[-1]
    np.testing.assert_allclose(end.translation, [0.3, 0.0, 1.0], atol=1e-9)
    for pose in executor.waypoints_in_world:
        assert np.linalg.norm(pose.translation[:2] - [0.5, 0.0]) == pytest.approx(0.2)
    yaw = pin.rpy.matrixToRpy(end.rotation)[2]
    assert yaw == pytest.approx(math.pi / 2)  # the hand turns with the lever


def test_the_duration_respects_both_velocity_limits() -> None:
    context = context_with_lever()
    executor = turn(90.0)
    executor.start(context)
    arc_s = 0.2 * math.pi / 2 / 0.1
    assert executor.state.nominal_execution_duration == pytest.approx(max(arc_s, 3.0))
    ((channel, message),) = context.outbox
    assert channel == channels.CONTROLLER_HAND_POSE_TRAJECTORY
    times = [waypoint.time_s for waypoint in message.waypoints]
    assert times == sorted(times) and times[-1] == pytest.approx(arc_s)
    steps = np.diff([[w.pose.position.x, w.pose.position.y] for w in message.waypoints], axis=0)
    assert np.max(np.linalg.norm(steps, axis=1)) / np.min(np.diff(times)) <= 0.1 + 1e-6


def test_translation_along_the_axis_moves_the_palm_along_it() -> None:
    context = context_with_lever()
    executor = turn(0.0, translation_m=0.05)
    executor.start(context)
    np.testing.assert_allclose(executor.waypoints_in_world[-1].translation, [0.5, 0.2, 1.05])


def test_it_succeeds_when_the_arm_task_reports_our_command_done() -> None:
    context = context_with_lever()
    executor = turn(30.0)
    executor.start(context)
    ((_, message),) = context.outbox
    task = task_tracking_t()
    task.task_name, task.command_id, task.progress = "left_arm", message.command_id, 1.0
    task.linear_error = task.angular_error = 0.0
    context.task_status = {"left_arm": task}
    context.now_s = executor.state.nominal_execution_duration
    assert executor.step(context) is ActionOutcome.SUCCEEDED


def test_an_unknown_object_frame_raises_with_its_name() -> None:
    context = context_with_lever()
    definition = ScrewPrimitiveActionDefinition(object_frame_name="DoorHinge")
    executor = ScrewPrimitiveActionExecutor(ScrewPrimitiveActionState(definition, 1))
    with pytest.raises(ValueError, match="DoorHinge"):
        executor.start(context)
