"""The base of every executor: the robot-side behaviour of one node."""

from __future__ import annotations

from typing import Generic, TypeVar

from behaviors.nodes.base.node_state import NodeState
from robot.behavior.execution_context import ExecutionContext

StateT = TypeVar("StateT", bound=NodeState)


class NodeExecutor(Generic[StateT]):
    """Runs one node on the robot. Control nodes (sequences, fallbacks) use it as it is.

    Lifecycle: ``__init__`` does no I/O; ``update`` runs every tick for every node, executing or
    not, and never blocks. The root executor calls it and turns an exception into the failure of
    this node, with the message in the node's log. An executor is generic in its node's state
    type (``NodeExecutor[DoorTraversalState]``), so ``self.state`` has that type.

    Args:
        state: the node's runtime state (its definition is ``state.definition``).
    """

    def __init__(self, state: StateT) -> None:
        self.state = state

    def update(self, context: ExecutionContext) -> None:
        """Every tick: keep status current (nothing for a plain grouping node)."""

    def entry(self, leaf: NodeState, context: ExecutionContext) -> NodeState | None:
        """When ``leaf``, below this node, is next: a node to continue at instead, or None."""
        return None

    def veto(self, leaf: NodeState, context: ExecutionContext) -> str | None:
        """Why ``leaf``, below this node, must not start now (it then fails), or None."""
        return None
