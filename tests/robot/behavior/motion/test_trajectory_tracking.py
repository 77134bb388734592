"""Tests of the motion executors' shared rules: limits, finiteness, task tracking, failures."""

from __future__ import annotations

import math

import numpy as np
import pytest

from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.nodes.motion.neck_action_state import NeckActionState
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl
from robot.behavior import executor_table
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.motion.pelvis_action_executor import PelvisActionExecutor
from robot.behavior.motion.trajectory_tracking import (
    MotionCommandError,
    TaskTracker,
    joint_targets_rad,
    require_finite,
    robot_description,
)
from robot.behavior.root_executor import RootExecutor

RUNNING, SUCCEEDED, FAILED = ActionOutcome.RUNNING, ActionOutcome.SUCCEEDED, ActionOutcome.FAILED


def neck_state() -> NeckActionState:
    return NeckActionState(NeckActionDefinition(name="look"), node_id=1)


def test_the_description_is_loaded_once() -> None:
    assert robot_description() is robot_description()


def test_nan_and_infinity_are_refused_naming_the_field() -> None:
    with pytest.raises(MotionCommandError, match="jointAnglesInDegrees must be finite"):
        require_finite([0.0, math.nan], "jointAnglesInDegrees")
    with pytest.raises(MotionCommandError, match="must be finite"):
        joint_targets_rad("neck", (math.inf, 0.0), "neck yaw, pitch")


def test_wrong_joint_count_is_refused_listing_the_joints() -> None:
    with pytest.raises(MotionCommandError, match="neck has 2 joints"):
        joint_targets_rad("neck", (0.0, 0.0, 0.0), "angles")


def test_targets_on_a_limit_pass_and_are_radians() -> None:
    upper_deg = math.degrees(
        robot_description().position_upper[robot_description().joint_index("neck_yaw")]
    )
    targets = joint_targets_rad("neck", (upper_deg, 0.0), "angles")
    assert targets == pytest.approx(np.radians([upper_deg, 0.0]))


def test_stale_older_and_holding_ids_keep_running(context, report) -> None:
    state = neck_state()
    tracker = TaskTracker("neck", 7, joint_space=True)
    assert tracker.update(state, context) is RUNNING  # no status at all
    report(context, "neck", 6, 1.0)
    assert tracker.update(state, context) is RUNNING
    report(context, "neck", 0, 1.0)
    assert tracker.update(state, context) is RUNNING


def test_an_older_id_after_ours_was_taken_means_superseded(context, report) -> None:
    state = neck_state()
    tracker = TaskTracker("neck", 7, joint_space=True)
    report(context, "neck", 7, 0.2)
    assert tracker.update(state, context) is RUNNING
    report(context, "neck", 3, 0.0)  # another node's command, sent before ours, re-sent
    assert tracker.update(state, context) is FAILED


def test_following_our_own_resend_is_not_a_supersede(context, report) -> None:
    state = neck_state()
    tracker = TaskTracker("neck", 7, joint_space=True)
    report(context, "neck", 7, 0.5)
    tracker.update(state, context)
    tracker.follow(9)
    assert tracker.update(state, context) is RUNNING  # still reports 7, ours
    report(context, "neck", 7, 1.0)
    assert tracker.update(state, context) is RUNNING  # the old one's end is not the new one's
    report(context, "neck", 9, 1.0)
    assert tracker.update(state, context) is SUCCEEDED


def test_nan_tracking_error_raises(context, report) -> None:
    report(context, "neck", 7, 1.0, angular_error_rad=math.nan)
    with pytest.raises(MotionCommandError, match="tracking errors of task 'neck'"):
        TaskTracker("neck", 7, joint_space=True).update(neck_state(), context)


def test_in_the_root_executor_an_unknown_frame_fails_only_that_node(context, monkeypatch) -> None:
    monkeypatch.setitem(executor_table.EXECUTORS, "PelvisActionDefinition", PelvisActionExecutor)
    root = ActionSequenceDefinition(name="root")
    root.children.append(PelvisActionDefinition(name="squat", parent_frame_name="Door"))
    tree = BehaviorTree(root, ReplicaRole.ROBOT)
    control = ExecutionControl(ModificationStamper(writer_id=1), ReplicaRole.ROBOT)
    control.automatic_execution = True
    executor = RootExecutor(tree, control)
    for _ in range(3):
        executor.tick(context)
        context.now_s += 0.1
    [leaf] = executor.leaves
    assert leaf.has_failed
    assert "unknown frame 'Door'" in leaf.recent_log_messages[-1]["message"]
    assert context.outbox == []
