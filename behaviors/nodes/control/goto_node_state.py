"""Runtime state of the GotoNode node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.control.goto_node_definition import GotoNodeDefinition


class GotoNodeState(ActionNodeState[GotoNodeDefinition]):
    """Runtime state of a goto: the leaf status, written by the robot."""

    definition_type = GotoNodeDefinition
