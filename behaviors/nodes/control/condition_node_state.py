"""Runtime state of the ConditionNode node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.control.condition_node_definition import ConditionNodeDefinition
from behaviors.values.scalar_types import Choice, Integer


class ConditionNodeState(ActionNodeState[ConditionNodeDefinition]):
    """Runtime state of a condition: its count and last result, written by the robot."""

    definition_type = ConditionNodeDefinition

    count = StatusSpec("count", Integer(minimum=0), 0, "how many times the condition has run")
    last_result = StatusSpec(
        "lastResult",
        Choice("NONE", "SUCCESS", "FAILURE"),
        "NONE",
        "the result of the last evaluation",
    )
