"""Execute-after lines: which leaf waits for which, ends on shown rows, lanes that never cross."""

from __future__ import annotations

from operator_ui.panels.tree_rows import visible_rows
from operator_ui.panels.wait_lines import wait_lines

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.tree.behavior_tree import BehaviorTree


def wait(name: str, after: str = "Previous") -> WaitActionDefinition:
    return WaitActionDefinition(name=name, execute_after_action=after)


def tree() -> BehaviorTree:
    root = ActionSequenceDefinition(name="root")
    group = ActionSequenceDefinition(name="group")
    group.children = [wait("a"), wait("b", "Beginning"), wait("c", "a")]
    root.children = [group, wait("d"), wait("e", "group"), wait("f", "d")]
    return BehaviorTree(root, ReplicaRole.ROBOT)


def test_only_leaves_that_wait_for_another_than_the_previous_get_a_line() -> None:
    behavior = tree()
    ids = {state.name: state.id for state in behavior}
    lines = wait_lines(behavior, visible_rows(behavior, set()))
    assert [(line.leaf_id, line.after, line.waited_id) for line in lines] == [
        (ids["b"], "Beginning", None),
        (ids["c"], "a", ids["a"]),
        (ids["e"], "group", ids["c"]),  # a named sequence: its last leaf
        (ids["f"], "d", ids["d"]),
    ]
    assert [line.end_row_id for line in lines] == [None, ids["a"], ids["c"], ids["d"]]


def test_overlapping_lines_take_different_lanes_and_disjoint_ones_share() -> None:
    behavior = tree()
    rows = visible_rows(behavior, set())
    index = {row.node_id: position for position, row in enumerate(rows)}
    lines = wait_lines(behavior, rows)
    spans = {
        line: sorted((index[line.leaf_id], index[line.end_row_id or line.leaf_id]))
        for line in lines
    }
    for first in lines:
        for second in lines:
            if first is not second and first.lane == second.lane:
                (a0, a1), (b0, b1) = spans[first], spans[second]
                assert a1 < b0 or b1 < a0, (first, second)
    # rows: root group a b c d e f; b (3) and c..a (2-4) overlap, e..c (4-6) fits beside b
    assert max(line.lane for line in lines) == 1
    by_leaf = {behavior.node(line.leaf_id).name: line.lane for line in lines}
    assert by_leaf == {"b": 0, "c": 1, "e": 0, "f": 1}


def test_a_line_to_a_collapsed_leaf_ends_on_its_shown_ancestor() -> None:
    behavior = tree()
    group = behavior.find("/group")
    lines = wait_lines(behavior, visible_rows(behavior, {group.id}))
    (line,) = [line for line in lines if behavior.node(line.leaf_id).name == "e"]
    assert line.waited_id == behavior.find("/group/c").id
    assert line.end_row_id == group.id
    assert {behavior.node(line.leaf_id).name for line in lines} == {"e", "f"}
