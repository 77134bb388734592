"""The executor table: every leaf type has an executor; the fallback for one that does not."""

from __future__ import annotations

import pytest

from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.registry.node_registry import NODE_TYPES
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.executor_table import EXECUTORS, executor_for, missing_executors


def test_every_leaf_type_has_its_executor_in_a_file_named_after_its_stem() -> None:
    for row in NODE_TYPES:
        executor_class = EXECUTORS.get(row.json_type)
        if row.is_leaf:
            assert executor_class is not None, row.json_type
        if executor_class is not None:
            assert executor_class.__module__.endswith(f".{row.stem}_executor")


def test_the_missing_executors_are_the_ones_not_in_the_table() -> None:
    assert set(missing_executors()) == {row.json_type for row in NODE_TYPES} - set(EXECUTORS)


def test_a_leaf_without_an_executor_fails_when_started_saying_so() -> None:
    executor = executor_for(ActionNodeState(ActionNodeDefinition(), 1))
    with pytest.raises(NotImplementedError, match="no executor for"):
        executor.start(ExecutionContext())
