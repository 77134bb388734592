"""Tests of NodeState: robot-written status, logs, and the all-or-nothing operator mirror."""

from __future__ import annotations

import math

import pytest

from behaviors.errors import OwnershipError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_state import MAX_LOG_MESSAGES
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState
from behaviors.values.value_error import InvalidValueError


def robot_state() -> WalkActionState:
    return WalkActionState(WalkActionDefinition(name="walk"), node_id=7)


def test_a_state_takes_its_name_from_the_definition() -> None:
    state = robot_state()
    assert state.name == "walk"
    state.definition.name = "stroll"
    assert state.name == "stroll"


def test_the_robot_logs_messages_with_level_text_and_time() -> None:
    state = robot_state()
    state.log("WARN", "slipped", 1.5)
    assert [dict(entry) for entry in state.recent_log_messages] == [
        {"level": "WARN", "message": "slipped", "timeS": 1.5}]


def test_only_the_most_recent_log_messages_are_kept() -> None:
    state = robot_state()
    for index in range(MAX_LOG_MESSAGES + 5):
        state.log("INFO", f"message {index}", float(index))
    messages = [entry["message"] for entry in state.recent_log_messages]
    assert len(messages) == MAX_LOG_MESSAGES
    assert messages[0] == "message 5" and messages[-1] == f"message {MAX_LOG_MESSAGES + 4}"


def test_a_log_level_outside_the_choices_suggests_the_closest() -> None:
    with pytest.raises(InvalidValueError, match="did you mean 'WARN'"):
        robot_state().log("warn", "x", 0.0)


def test_an_operator_cannot_log() -> None:
    state = WalkActionState(WalkActionDefinition(), node_id=7, role=ReplicaRole.OPERATOR)
    with pytest.raises(OwnershipError):
        state.log("INFO", "hello", 0.0)
    assert state.recent_log_messages == ()


def test_the_payload_carries_the_id_status_and_definition() -> None:
    state = robot_state()
    state.completed_footsteps = 3
    message = state.to_lcm()
    assert (message.id, message.completed_footsteps, message.definition.name) == (7, 3, "walk")


def test_an_operator_mirrors_the_robot_status() -> None:
    robot = robot_state()
    robot.is_executing = True
    robot.position_error = 0.02
    mirror = WalkActionState(WalkActionDefinition(), node_id=7, role=ReplicaRole.OPERATOR)
    mirror.mirror_lcm(type(robot.to_lcm()).decode(robot.to_lcm().encode()))
    assert mirror.values() == robot.values()


def test_a_bad_status_in_a_payload_changes_nothing_and_names_the_field() -> None:
    robot = robot_state()
    robot.is_active = False
    message = robot.to_lcm()
    message.completed_footsteps = -1  # after isActive in field order
    mirror = WalkActionState(WalkActionDefinition(), node_id=7, role=ReplicaRole.OPERATOR)
    with pytest.raises(InvalidValueError, match="^completedFootsteps: expected at least 0"):
        mirror.mirror_lcm(message)
    assert mirror.is_active is True


def test_a_nan_status_in_a_payload_is_rejected() -> None:
    message = robot_state().to_lcm()
    message.position_error = math.nan
    with pytest.raises(InvalidValueError, match="^positionError: .*finite"):
        robot_state().mirror_lcm(message)
