"""Tick-by-tick tests of the pelvis executor: a pose in a frame, resolved into the world."""

from __future__ import annotations

import math
from typing import Any

import pinocchio as pin
import pytest

from behaviors.frames.frame_errors import UnknownFrameError
from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.nodes.motion.pelvis_action_state import PelvisActionState
from lcmtypes import channels, pelvis_trajectory_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.pelvis_action_executor import PelvisActionExecutor

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED


def pelvis(**fields: Any) -> PelvisActionExecutor:
    definition = PelvisActionDefinition(name="crouch", **fields)
    return PelvisActionExecutor(PelvisActionState(definition, node_id=3))


def test_pose_in_mid_feet_is_sent_in_world(context) -> None:
    pose = POSE.default(x=0.1, z=0.8, yawInDegrees=30.0)
    executor = pelvis(pelvis_pose=pose, trajectory_duration=2.5)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_PELVIS_TRAJECTORY
    assert message.mode == pelvis_trajectory_t.MODE_POSE
    assert message.frame_name == "World"
    [waypoint] = message.waypoints
    assert waypoint.time_s == 2.5
    position = waypoint.pose.position
    # mid-feet is at (1, 2) facing +y: 0.1 m forward is +y in the world
    assert (position.x, position.y, position.z) == pytest.approx((1.0, 2.1, 0.8))
    q = waypoint.pose.orientation
    yaw_rad = pin.rpy.matrixToRpy(pin.Quaternion(q.w, q.x, q.y, q.z).matrix())[2]
    assert yaw_rad == pytest.approx(math.radians(120.0))
    assert executor.state.nominal_execution_duration == 2.5


def test_runs_until_done_within_tolerance_then_succeeds(context, report, tick) -> None:
    executor = pelvis()
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "pelvis", command_id, 1.0, 0.2, 0.0)  # done but 20 cm off
    assert tick(executor, context) == [RUNNING]
    assert executor.state.position_error == pytest.approx(0.2)
    report(context, "pelvis", command_id, 1.0, 0.01, math.radians(1.0))
    assert tick(executor, context) == [SUCCEEDED]
    assert executor.state.orientation_error == pytest.approx(1.0)


def test_fails_on_a_superseding_command(context, report, tick) -> None:
    executor = pelvis()
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "pelvis", command_id, 0.2)
    tick(executor, context)
    report(context, "pelvis", command_id + 1, 0.0)
    assert tick(executor, context) == [FAILED]


def test_times_out(context, tick) -> None:
    executor = pelvis(trajectory_duration=0.5)
    executor.start(context)
    assert tick(executor, context, 26)[-1] is FAILED


def test_preview_queues_nothing(context) -> None:
    context.preview = True
    executor = pelvis()
    executor.start(context)
    assert context.outbox == [] and executor.message.num_waypoints == 1


def test_unknown_frame_raises_naming_it(context) -> None:
    with pytest.raises(UnknownFrameError, match="'door_handle'"):
        pelvis(parent_frame_name="door_handle").start(context)
