"""The base of every executor: the robot-side behaviour of one node."""

from __future__ import annotations

from typing import Any, ClassVar, Generic, TypeVar

from behaviors.nodes.base.node_state import NodeState
from robot.behavior.execution_context import ExecutionContext

StateT = TypeVar("StateT", bound=NodeState)

PER_TICK_METHODS = frozenset({"update", "entry", "veto", "can_execute"})
"""The methods the root executor calls only where they do something (``overrides``)."""


class NodeExecutor(Generic[StateT]):
    """Runs one node on the robot. Control nodes (sequences, fallbacks) use it as it is.

    Lifecycle: ``__init__`` does no I/O; ``update`` runs every tick for every node, executing or
    not, and never blocks. The root executor calls it and turns an exception into the failure of
    this node, with the message in the node's log. An executor is generic in its node's state
    type (``NodeExecutor[DoorTraversalState]``), so ``self.state`` has that type.

    The root executor calls ``update``, ``entry``, ``veto`` and ``can_execute`` only on the
    executors that define their own (``overrides``), so that a tick costs what the nodes that do
    something cost; one assigned on an instance counts too, and is noticed (``rebinds``).

    Attributes:
        rebinds: counts assignments of those methods on instances, for every executor.

    Args:
        state: the node's runtime state (its definition is ``state.definition``).
    """

    rebinds: ClassVar[int] = 0

    def __init__(self, state: StateT) -> None:
        self.state = state

    def __setattr__(self, name: str, value: Any) -> None:
        super().__setattr__(name, value)
        if name in PER_TICK_METHODS:
            NodeExecutor.rebinds += 1

    def overrides(self, name: str, base: type) -> bool:
        """Whether this executor's method ``name`` is another than ``base``'s."""
        method = getattr(self, name)
        return getattr(method, "__func__", None) is not getattr(base, name)

    def update(self, context: ExecutionContext) -> None:
        """Every tick: keep status current (nothing for a plain grouping node)."""

    def entry(self, leaf: NodeState, context: ExecutionContext) -> NodeState | None:
        """When ``leaf``, below this node, is next: a node to continue at instead, or None."""
        return None

    def veto(self, leaf: NodeState, context: ExecutionContext) -> str | None:
        """Why ``leaf``, below this node, must not start now (it then fails), or None."""
        return None
