"""Tick-by-tick tests of the arm executor: presets, joint angles and palm poses in a frame."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from behaviors.frames.frame_errors import UnknownFrameError
from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.arm_action_state import ArmActionState
from lcmtypes import arm_trajectory_t, channels, hand_pose_trajectory_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.arm_action_executor import ArmActionExecutor
from robot.behavior.motion.trajectory_tracking import MotionCommandError, robot_description

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED


def arm(**fields: Any) -> ArmActionExecutor:
    definition = ArmActionDefinition(name="reach", **fields)
    return ArmActionExecutor(ArmActionState(definition, node_id=5))


def test_preset_sends_the_description_s_mirrored_angles(context) -> None:
    executor = arm(side="RIGHT", preset="WAVE", trajectory_duration=3.0)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_ARM_TRAJECTORY
    assert message.side == arm_trajectory_t.RIGHT
    assert message.time_s == [3.0]
    expected = robot_description().arm_preset("WAVE", "RIGHT").tolist()
    assert message.positions == [pytest.approx(expected)]
    assert message.velocities == [[0.0] * 7]


def test_joint_angles_are_converted_to_radians(context) -> None:
    angles_deg = (-30.0, 20.0, 10.0, 90.0, 0.0, 15.0, -15.0)
    executor = arm(mode="JOINT_ANGLES", joint_angles_in_degrees=angles_deg)
    executor.start(context)
    positions = context.outbox[0][1].positions[0]
    assert positions == pytest.approx([math.radians(v) for v in angles_deg])


def test_out_of_range_joint_angle_is_refused_naming_the_joint(context) -> None:
    executor = arm(mode="JOINT_ANGLES", joint_angles_in_degrees=(0, 0, 0, -10.0, 0, 0, 0))
    with pytest.raises(MotionCommandError, match="left_elbow target -10.0 deg"):
        executor.start(context)


def test_hand_pose_is_resolved_in_its_frame_and_sent_in_world(context) -> None:
    pose = POSE.default(x=0.4, y=0.2, z=0.1)
    executor = arm(mode="HAND_POSE", palm_parent_frame_name="Chest", palm_pose=pose)
    executor.start(context)
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_HAND_POSE_TRAJECTORY
    assert message.side == hand_pose_trajectory_t.LEFT and message.frame_name == "World"
    expected = context.frames.pose_in_world("Chest").act(np.array([0.4, 0.2, 0.1]))
    position = message.waypoints[0].pose.position
    assert (position.x, position.y, position.z) == pytest.approx(tuple(expected))
    # chest at 1.2 m above (1, 2), facing +y: 0.4 m forward is +y, 0.2 m left is -x
    assert (position.x, position.y, position.z) == pytest.approx((0.8, 2.4, 1.3))
    assert message.control_frame.orientation.w == 1.0


def test_hand_pose_succeeds_within_the_definition_s_tolerances(context, report, tick) -> None:
    executor = arm(
        mode="HAND_POSE", side="RIGHT", position_tolerance=0.02, orientation_tolerance_in_degrees=5
    )
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "right_arm", command_id, 1.0, 0.03, math.radians(1.0))
    assert tick(executor, context) == [RUNNING]
    assert executor.state.position_error == pytest.approx(0.03)
    report(context, "right_arm", command_id, 1.0, 0.01, math.radians(6.0))
    assert tick(executor, context) == [RUNNING]
    report(context, "right_arm", command_id, 1.0, 0.01, math.radians(4.0))
    assert tick(executor, context) == [SUCCEEDED]
    assert executor.state.orientation_error == pytest.approx(4.0)


def test_joint_mode_tracks_the_joint_error(context, report, tick) -> None:
    executor = arm(preset="READY")
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "left_arm", command_id, 0.5, 0.0, math.radians(20.0))
    assert tick(executor, context) == [RUNNING]
    assert executor.state.joint_error == pytest.approx(20.0)
    report(context, "left_arm", command_id, 1.0, 0.0, math.radians(0.5))
    assert tick(executor, context) == [SUCCEEDED]


def test_fails_on_a_superseding_command(context, report, tick) -> None:
    executor = arm()
    executor.start(context)
    command_id = context.outbox[0][1].command_id
    report(context, "left_arm", command_id, 0.4)
    tick(executor, context)
    report(context, "left_arm", command_id + 1, 0.0)
    assert tick(executor, context) == [FAILED]
    assert "superseded" in executor.state.recent_log_messages[-1]["message"]


def test_times_out(context, tick) -> None:
    executor = arm(trajectory_duration=1.0)
    executor.start(context)
    assert tick(executor, context, 41)[-1] is FAILED


def test_preview_computes_the_palm_target_and_queues_nothing(context) -> None:
    context.preview = True
    executor = arm(mode="HAND_POSE")
    executor.start(context)
    assert context.outbox == [] and executor.message.num_waypoints == 1


def test_unknown_frame_raises_naming_it(context) -> None:
    with pytest.raises(UnknownFrameError, match="'door_lever'"):
        arm(mode="HAND_POSE", palm_parent_frame_name="door_lever").start(context)


def test_a_stopped_arm_holds_where_it_is_and_logs_why(context) -> None:
    executor = arm(side="RIGHT", preset="WAVE", trajectory_duration=3.0)
    executor.start(context)
    names = robot_description().joint_group("right_arm")
    context.joint_positions = {name: 0.1 * i for i, name in enumerate(names)}
    context.outbox.clear()
    executor.stop(context, "deleted from the tree")
    [(channel, message)] = context.outbox
    assert channel == channels.CONTROLLER_ARM_TRAJECTORY
    assert message.side == arm_trajectory_t.RIGHT and message.time_s == [0.0]
    assert message.positions == [pytest.approx([0.1 * i for i in range(len(names))])]
    assert executor.state.recent_log_messages[-1]["message"] == "stopped: deleted from the tree"


def test_a_stopped_palm_pose_holds_the_arm_in_joint_space(context) -> None:
    executor = arm(mode="HAND_POSE", palm_parent_frame_name="Chest", palm_pose=POSE.default())
    executor.start(context)
    context.joint_positions = {name: 0.0 for name in robot_description().joint_group("left_arm")}
    context.outbox.clear()
    executor.stop(context, "skipped")
    assert [channel for channel, _ in context.outbox] == [channels.CONTROLLER_ARM_TRAJECTORY]


def test_stopping_an_arm_with_no_robot_state_says_what_is_missing(context) -> None:
    executor = arm(side="LEFT", preset="WAVE")
    executor.start(context)
    with pytest.raises(MotionCommandError, match="cannot hold the left_arm where it is"):
        executor.stop(context, "deleted from the tree")
