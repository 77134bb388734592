"""Checkpoint: an instant, named landmark; a jump target for Goto, the operator and AI2R."""

from __future__ import annotations

from behaviors.nodes.base.action_node_definition import ActionNodeDefinition


class CheckpointNodeDefinition(ActionNodeDefinition):
    """Checkpoint: an instant, named landmark; a jump target for Goto, the operator and AI2R."""

    json_type = "CheckpointNodeDefinition"
    wire_type_byte = 5
    stem = "checkpoint_node"
