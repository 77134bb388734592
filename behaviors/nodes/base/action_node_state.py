"""The runtime state of a leaf: execution flags and progress, written by the robot."""

from __future__ import annotations

from typing import TypeVar

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import DURATION
from behaviors.nodes.base.node_state import NodeState
from behaviors.values.scalar_types import Boolean

ActionDefinitionT = TypeVar("ActionDefinitionT", bound=ActionNodeDefinition)


class ActionNodeState(NodeState[ActionDefinitionT]):
    """Execution status of a leaf. Every field here is written by the robot only."""

    definition_type = ActionNodeDefinition

    is_next_for_execution = StatusSpec(
        "isNextForExecution", Boolean(), False, "whether the next execution index points here"
    )
    can_execute = StatusSpec(
        "canExecute", Boolean(), True, "whether the executor could start this leaf now"
    )
    is_executing = StatusSpec("isExecuting", Boolean(), False, "whether the leaf is running")
    has_failed = StatusSpec(
        "hasFailed",
        Boolean(),
        False,
        "whether the last execution failed (cleared by failure reset)",
    )
    nominal_execution_duration = StatusSpec(
        "nominalExecutionDuration", DURATION, 0.0, "how long the leaf is expected to take [s]"
    )
    elapsed_execution_time = StatusSpec(
        "elapsedExecutionTime", DURATION, 0.0, "robot time since the leaf started [s]"
    )
