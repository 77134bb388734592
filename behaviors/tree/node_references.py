"""How a leaf's ``executeAfterAction`` and a goto's ``nodeToGoto`` name other nodes."""

from __future__ import annotations

from collections.abc import Iterator

from behaviors.nodes.base.action_node_definition import BEGINNING, PREVIOUS
from behaviors.nodes.base.node_definition import NodeDefinition

NEXT = "Next"


def execute_after_candidates(
    root: NodeDefinition, leaf: NodeDefinition
) -> Iterator[NodeDefinition]:
    """Nodes a name in ``leaf.executeAfterAction`` may refer to, nearest first.

    Those are the nodes before the leaf in depth-first order: its ancestors (meaning: wait for the
    last leaf before the ancestor begins) and the nodes that precede it (meaning: wait for that
    node's last leaf).
    """
    order = list(root.walk())
    index = next((i for i, node in enumerate(order) if node is leaf), 0)
    return reversed(order[:index])


def resolve_execute_after(root: NodeDefinition, leaf: NodeDefinition) -> NodeDefinition | None:
    """The node ``leaf`` waits for, or None for Beginning, Previous at the start, or no match."""
    name = str(leaf.execute_after_action)  # type: ignore[attr-defined]
    if name == BEGINNING:
        return None
    if name == PREVIOUS:
        leaves = list(root.leaves())
        index = next(i for i, candidate in enumerate(leaves) if candidate is leaf)
        return leaves[index - 1] if index > 0 else None
    return next((node for node in execute_after_candidates(root, leaf) if node.name == name), None)


def resolve_goto(root: NodeDefinition, name: str) -> NodeDefinition | None:
    """The node a goto names (the first with that name, depth first), or None."""
    return next((node for node in root.walk() if node.name == name), None)


def waited_leaf(root: NodeDefinition, leaf: NodeDefinition) -> NodeDefinition | None:
    """The leaf that must finish before ``leaf`` may start, or None if it may start at once.

    A named leaf is waited for itself; a named ancestor means the last leaf before the ancestor
    begins; any other named node means its last leaf (or the last leaf before it, when it has
    none). A dangling name waits for nothing; the loader rejects those.
    """
    target = resolve_execute_after(root, leaf)
    if target is None or target.is_leaf:
        return target
    order = list(root.walk())
    position = next(i for i, node in enumerate(order) if node is target)
    below = list(target.leaves())
    inside = any(node is leaf for node in target.walk())
    if below and not inside:
        return below[-1]
    preceding = [node for node in order[:position] if node.is_leaf]
    return preceding[-1] if preceding else None
