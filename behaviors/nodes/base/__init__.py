"""Base classes shared by every node type's definition and state."""

from __future__ import annotations

from behaviors.nodes.base.action_node_definition import (
    BEGINNING,
    PREVIOUS,
    ActionNodeDefinition,
)
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState

__all__ = [
    "BEGINNING",
    "PREVIOUS",
    "ActionNodeDefinition",
    "ActionNodeState",
    "NodeDefinition",
    "NodeState",
]
