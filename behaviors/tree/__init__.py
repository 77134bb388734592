"""The behavior tree: topology, ids, leaf order, and how nodes name each other."""

from __future__ import annotations

from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.node_references import (
    NEXT,
    execute_after_candidates,
    resolve_execute_after,
    resolve_goto,
    waited_leaf,
)

__all__ = [
    "NEXT",
    "BehaviorTree",
    "execute_after_candidates",
    "resolve_execute_after",
    "resolve_goto",
    "waited_leaf",
]
