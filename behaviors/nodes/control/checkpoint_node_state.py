"""Runtime state of the CheckpointNode node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.control.checkpoint_node_definition import CheckpointNodeDefinition


class CheckpointNodeState(ActionNodeState[CheckpointNodeDefinition]):
    """Runtime state of a checkpoint: the leaf status, written by the robot."""

    definition_type = CheckpointNodeDefinition
