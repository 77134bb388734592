"""The tree panel's rows as data: which nodes are visible, at what depth, in what status."""

from __future__ import annotations

from typing import NamedTuple

from behaviors.cli.outline import short_type
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.tree.behavior_tree import BehaviorTree

NEXT, EXECUTING, FAILED, SUCCEEDED, INACTIVE, PENDING, CONTROL = (
    "next",
    "executing",
    "failed",
    "succeeded",
    "inactive",
    "pending",
    "control",
)


class Row(NamedTuple):
    """One visible row.

    Attributes:
        node_id: the node.
        depth: 0 for the root.
        is_leaf: leaves get the execution arrow and a progress bar.
        has_children: containers get a chevron.
    """

    node_id: int
    depth: int
    is_leaf: bool
    has_children: bool


def visible_rows(tree: BehaviorTree, collapsed: set[int]) -> list[Row]:
    """Every node whose ancestors are all expanded, depth first."""
    rows: list[Row] = []
    stack: list[tuple[NodeState, int]] = [(tree.root, 0)]
    while stack:
        state, depth = stack.pop()
        rows.append(Row(state.id, depth, state.definition.is_leaf, bool(state.children)))
        if state.id not in collapsed:
            stack.extend((child, depth + 1) for child in reversed(state.children))
    return rows


def row_status(state: NodeState, leaf_index: int | None, next_index: int) -> str:
    """How a row is drawn: next, executing, failed, succeeded, pending, inactive, or control.

    The robot reports next, executing and failed per leaf; a leaf before the next index that is
    neither executing nor failed has run and succeeded (or was skipped by a jump); a leaf after
    it is pending.
    """
    if not state.is_active:
        return INACTIVE
    if not isinstance(state, ActionNodeState):
        return CONTROL
    if state.has_failed:
        return FAILED
    if state.is_executing:
        return EXECUTING
    if state.is_next_for_execution:
        return NEXT
    if leaf_index is not None and leaf_index < next_index:
        return SUCCEEDED
    return PENDING


def row_label(state: NodeState, unsaved: bool) -> str:
    """``Type  name`` with ``*`` when changed since the last save."""
    return f"{short_type(state.definition)}  {state.name}{' *' if unsaved else ''}"


def progress(state: NodeState) -> float | None:
    """Elapsed over nominal duration of an executing leaf, or None."""
    if not isinstance(state, ActionNodeState) or not state.is_executing:
        return None
    nominal = state.nominal_execution_duration
    return min(1.0, state.elapsed_execution_time / nominal) if nominal > 0 else 0.0
