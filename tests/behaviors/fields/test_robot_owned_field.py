"""Tests of RobotOwnedField: only the robot writes status, operators mirror it."""

from __future__ import annotations

import pytest

from behaviors.errors import OwnershipError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.fields.robot_owned_field import RobotOwnedField
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.nodes.motion.wait_action_state import WaitActionState


def test_the_robot_writes_status_and_marks_it_fresh_when_it_changes() -> None:
    field = RobotOwnedField(False)
    field.write(True, ReplicaRole.ROBOT)
    assert (field.value, field.fresh) == (True, True)


def test_writing_the_same_status_again_does_not_mark_it_fresh() -> None:
    field = RobotOwnedField(0.5)
    field.write(0.5, ReplicaRole.ROBOT)
    assert field.fresh is False


def test_an_operator_write_raises_and_changes_nothing() -> None:
    field = RobotOwnedField(False)
    with pytest.raises(OwnershipError, match="operator replica"):
        field.write(True, ReplicaRole.OPERATOR)
    assert (field.value, field.fresh) == (False, False)


def test_an_operator_mirrors_the_robot_value_without_arbitration() -> None:
    field = RobotOwnedField(3)
    field.mirror(1)
    assert field.value == 1


def test_setting_status_on_an_operator_state_raises_and_changes_nothing() -> None:
    state = WaitActionState(WaitActionDefinition(), node_id=1, role=ReplicaRole.OPERATOR)
    with pytest.raises(OwnershipError):
        state.is_executing = True
    assert state.is_executing is False
    assert state.fields["isExecuting"].fresh is False  # type: ignore[union-attr]


def test_setting_status_on_the_robot_state_works() -> None:
    state = WaitActionState(WaitActionDefinition(), node_id=1, role=ReplicaRole.ROBOT)
    state.elapsed_execution_time = 0.25
    assert state.elapsed_execution_time == 0.25
