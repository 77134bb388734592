"""Executor of the ActionSequence node type."""

from __future__ import annotations

from behaviors.nodes.control.action_sequence_state import ActionSequenceState
from robot.behavior.node_executor import NodeExecutor


class ActionSequenceExecutor(NodeExecutor[ActionSequenceState]):
    """A sequence only groups: its leaves run in the one big depth-first sequence."""
