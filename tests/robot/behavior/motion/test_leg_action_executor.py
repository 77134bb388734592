"""Tick-by-tick tests of the leg executor: one foot to a pose in a frame."""

from __future__ import annotations

from typing import Any

import pytest

from behaviors.frames.frame_errors import UnknownFrameError
from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition
from behaviors.nodes.motion.leg_action_state import LegActionState
from lcmtypes import channels, foot_trajectory_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.leg_action_executor import LegActionExecutor

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED


def leg(**fields: Any) -> LegActionExecutor:
    definition = LegActionDefinition(name="lift", **fields)
    return LegActionExecutor(LegActionState(definition, node_id=4))


def test_right_foot_pose_is_sent_in_world(context) -> None:
    executor = leg(side="RIGHT", foot_pose=POSE.default(y=-0.1, z=0.15), trajectory_duration=1.0)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_FOOT_TRAJECTORY
    assert message.side == foot_trajectory_t.RIGHT
    assert message.frame_name == "World" and message.load_at_end is False
    position = message.waypoints[0].pose.position
    # facing +y, the robot's right (-y in mid-feet) is +x in the world
    assert (position.x, position.y, position.z) == pytest.approx((1.1, 2.0, 0.15))


def test_tracks_the_side_s_foot_task(context, report, tick) -> None:
    executor = leg(side="RIGHT")
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "left_foot", command_id, 1.0)  # the other foot's task is not ours
    assert tick(executor, context) == [RUNNING]
    report(context, "right_foot", command_id, 0.5, 0.05)
    assert tick(executor, context) == [RUNNING]
    assert executor.state.position_error == pytest.approx(0.05)
    report(context, "right_foot", command_id, 1.0, 0.002)
    assert tick(executor, context) == [SUCCEEDED]


def test_fails_on_a_superseding_command(context, report, tick) -> None:
    executor = leg()
    executor.start(context)
    report(context, "left_foot", context.outbox[0][1].command_id + 1, 0.0)
    assert tick(executor, context) == [FAILED]


def test_times_out(context, tick) -> None:
    executor = leg(trajectory_duration=1.0)
    executor.start(context)
    assert tick(executor, context, 41)[-1] is FAILED


def test_preview_queues_nothing(context) -> None:
    context.preview = True
    leg().start(context)
    assert context.outbox == []


def test_unknown_frame_raises_naming_it(context) -> None:
    with pytest.raises(UnknownFrameError, match="'MidFeet'"):
        leg(parent_frame_name="MidFeet").start(context)
