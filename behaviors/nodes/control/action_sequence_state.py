"""Runtime state of the ActionSequence node type."""

from __future__ import annotations

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition


class ActionSequenceState(NodeState[ActionSequenceDefinition]):
    """Runtime state of an action sequence: the base status, written by the robot."""

    definition_type = ActionSequenceDefinition
