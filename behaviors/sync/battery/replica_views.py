"""Comparable views of a replica (shape, content, execution, status) and its tree's invariants."""

from __future__ import annotations

from typing import Any

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.last_modified import LastModified
from behaviors.sync.battery.recorded_write import EXECUTION
from behaviors.sync.tree_replica import TreeReplica


def tree_problem(replica: TreeReplica) -> str | None:
    """What is wrong with the replica's tree as a tree, or None: every node reachable once,
    registered, with parent pointers and both child lists agreeing."""
    tree = replica.tree
    if tree is None:
        return None
    if tree.root.id != replica.root_id:
        return f"tree root {tree.root.id} != root id {replica.root_id}"
    if tree.root.parent is not None:
        return "the root has a parent"
    seen: set[int] = set()
    stack = [tree.root]
    while stack:
        state = stack.pop()
        if state.id in seen:
            return f"node {state.id} reached twice"
        seen.add(state.id)
        if state.id not in tree or replica.node(state.id) is not state:
            return f"node {state.id} not registered"
        if state.definition.children != [child.definition for child in state.children]:
            return f"definition.children of {state.id} differs from state.children"
        if len({id(child) for child in state.children}) != len(state.children):
            return f"node {state.id} holds a child twice"
        if state.definition.is_leaf and state.children:
            return f"leaf {state.id} has children"
        for child in state.children:
            if child.parent is not state:
                return f"parent pointer of {child.id} is wrong"
            stack.append(child)
    if len(tree) != len(seen):
        return f"{len(tree)} nodes registered, {len(seen)} reachable"
    return None


def shape(replica: TreeReplica) -> list[tuple[int, str, int, list[int]]]:
    """Every node's id, type, parent and children in order."""
    return [
        (
            state.id,
            state.definition.json_type,
            state.parent.id if state.parent else 0,
            [child.id for child in state.children],
        )
        for state in replica.tree or ()
    ]


def content(replica: TreeReplica) -> dict[int, dict[str, tuple[Any, LastModified]]]:
    """Every node's bidirectional fields with their records."""
    return {
        state.id: {
            name: (field.value, field.modified)
            for name, field in state.definition.fields.items()
            if isinstance(field, BidirectionalField)
        }
        for state in replica.tree or ()
    }


def execution(replica: TreeReplica) -> dict[str, tuple[Any, LastModified]]:
    """The execution fields with their records."""
    return {
        name: (field.value, field.modified)  # type: ignore[union-attr]
        for name, field in replica.control.fields.items()
    }


def status(replica: TreeReplica) -> dict[int, dict[str, Any]]:
    """Every node's field values, status included."""
    return {state.id: state.values() for state in replica.tree or ()}


def field_record(replica: TreeReplica, node_id: int, name: str) -> LastModified | None:
    """The record of one field (``EXECUTION`` for execution fields), None if the node is absent."""
    if node_id == EXECUTION:
        return replica.control.fields[name].modified  # type: ignore[union-attr]
    if replica.tree is None or node_id not in replica.tree:
        return None
    return replica.node(node_id).definition.fields[name].modified  # type: ignore[union-attr]


def disagreement(robot: TreeReplica, replica: TreeReplica) -> str | None:
    """How an operator replica differs from the robot's, or None when it holds the same."""
    if replica.root_id != robot.root_id:
        return "root differs"
    if shape(replica) != shape(robot):
        return "topology differs"
    if content(replica) != content(robot):
        return "field values differ"
    if execution(replica) != execution(robot):
        return "execution differs"
    if status(replica) != status(robot):
        return "mirrored status differs"
    if replica.waiting_for_data:
        return f"still waiting for data of {sorted(replica.waiting_for_data)}"
    return None
