"""Goto: moves the next execution index to a named node or the next leaf; completes at once."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.values.scalar_types import Text


class GotoNodeDefinition(ActionNodeDefinition):
    """Goto: moves the next execution index to a named node or the next leaf; completes at once."""

    json_type = "GotoNodeDefinition"
    wire_type_byte = 4
    stem = "goto_node"

    node_to_goto = FieldSpec(
        "nodeToGoto", Text(), "Next", "the node to jump to (its first leaf), or Next"
    )
