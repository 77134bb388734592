"""The tree panel's execute-after lines as data: which leaf waits for which, in which lane."""

from __future__ import annotations

from typing import NamedTuple

from operator_ui.panels.tree_rows import Row

from behaviors.nodes.base.action_node_definition import PREVIOUS
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.node_references import waited_leaf


class WaitLine(NamedTuple):
    """A leaf whose ``executeAfterAction`` is not Previous, drawn in the right margin.

    Attributes:
        leaf_id: the leaf that waits.
        after: its ``executeAfterAction`` as authored.
        waited_id: the leaf it waits for (``waited_leaf``), or None when it waits for nothing
            (Beginning, or a node with no leaf before it).
        end_row_id: the row the line ends at: the waited leaf, or its nearest shown ancestor
            while it is collapsed away; None when it waits for nothing.
        lane: 0 nearest the rows; lines whose rows overlap get different lanes.
    """

    leaf_id: int
    after: str
    waited_id: int | None
    end_row_id: int | None
    lane: int


def wait_lines(tree: BehaviorTree, rows: list[Row]) -> list[WaitLine]:
    """One line per shown leaf that waits for another node than the previous leaf, row order.

    Lines get lanes so that no two lines over a common row share one, shorter lines nearer
    the rows (RDX's right margin).
    """
    shown = {row.node_id: index for index, row in enumerate(rows)}
    state_of = {id(state.definition): state for state in tree}
    parent_of = {child.id: state.id for state in tree for child in state.children}
    root = tree.root.definition
    found: list[tuple[int, str, int | None, int | None]] = []
    for row in rows:
        definition = tree.node(row.node_id).definition
        if not definition.is_leaf:
            continue
        after = str(definition.execute_after_action)  # type: ignore[attr-defined]
        if after == PREVIOUS:
            continue
        waited = waited_leaf(root, definition)
        waited_id = state_of[id(waited)].id if waited is not None else None
        end = waited_id
        while end is not None and end not in shown:
            end = parent_of.get(end)
        found.append((row.node_id, after, waited_id, end))

    def span(item: tuple[int, str, int | None, int | None]) -> tuple[int, int]:
        ends = (shown[item[0]], shown[item[3]] if item[3] is not None else shown[item[0]])
        return min(ends), max(ends)

    lanes: list[list[tuple[int, int]]] = []
    lines: list[WaitLine] = []
    for item in sorted(found, key=lambda item: span(item)[1] - span(item)[0]):
        top, bottom = span(item)
        lane = next(
            (
                index
                for index, taken in enumerate(lanes)
                if all(bottom < first or top > last for first, last in taken)
            ),
            len(lanes),
        )
        if lane == len(lanes):
            lanes.append([])
        lanes[lane].append((top, bottom))
        lines.append(WaitLine(*item, lane))
    return sorted(lines, key=lambda line: shown[line.leaf_id])
