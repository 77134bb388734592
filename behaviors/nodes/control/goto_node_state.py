"""Runtime state of the GotoNode node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.control.goto_node_definition import GotoNodeDefinition


class GotoNodeState(ActionNodeState):
    """Runtime state of a goto; it adds nothing to the leaf status."""

    definition_type = GotoNodeDefinition
