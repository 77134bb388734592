"""Executor of the ActionSequence node type."""

from __future__ import annotations

from robot.behavior.node_executor import NodeExecutor


class ActionSequenceExecutor(NodeExecutor):
    """A sequence only groups: its leaves run in the one big depth-first sequence."""
