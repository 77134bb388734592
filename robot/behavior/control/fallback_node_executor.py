"""Executor of the FallbackNode node type."""

from __future__ import annotations

from behaviors.nodes.control.fallback_node_state import FallbackNodeState
from robot.behavior.node_executor import NodeExecutor


class FallbackNodeExecutor(NodeExecutor[FallbackNodeState]):
    """A fallback's try and catch are jumps in the leaf sequence, made by the root executor.

    The root executor writes the fallback's ``phase`` (TRYING, CATCHING, SUCCEEDED) as its
    try group runs and ends.
    """
