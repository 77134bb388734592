"""The definition of a leaf: anything that executes, with the node it waits for."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.values.scalar_types import Text

PREVIOUS = "Previous"
BEGINNING = "Beginning"


class ActionNodeDefinition(NodeDefinition):
    """A leaf of the tree. ``executeAfterAction`` names what it waits for.

    "Previous" (the leaf before it), "Beginning" (nothing), or a node name: a node before the leaf
    means that node's last leaf; an ancestor of the leaf means the last leaf before that ancestor
    begins.
    """

    is_leaf = True

    execute_after_action = FieldSpec(
        "executeAfterAction",
        Text(),
        PREVIOUS,
        "what this leaf waits for: Previous, Beginning, or a node name",
    )
