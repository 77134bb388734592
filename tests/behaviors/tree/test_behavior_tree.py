"""Tests of BehaviorTree: ids, leaf order, paths, and topology edits keeping both trees aligned."""

from __future__ import annotations

import pytest

from behaviors.errors import BehaviorTreeError, OwnershipError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.control.condition_node_definition import ConditionNodeDefinition
from behaviors.nodes.control.fallback_node_definition import FallbackNodeDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.registry import by_json_type
from behaviors.tree import BehaviorTree


def group(cls: type[NodeDefinition], name: str, *children: NodeDefinition) -> NodeDefinition:
    definition = cls(name=name)
    definition.children.extend(children)
    return definition


def wait(name: str) -> NodeDefinition:
    return WaitActionDefinition(name=name)


@pytest.fixture
def tree() -> BehaviorTree:
    """root ─ A [a1, a2] ─ b ─ C (fallback) [c1 (condition), D [d1]]"""
    return BehaviorTree(group(
        ActionSequenceDefinition, "root",
        group(ActionSequenceDefinition, "A", wait("a1"), wait("a2")),
        wait("b"),
        group(FallbackNodeDefinition, "C", ConditionNodeDefinition(name="c1"),
              group(ActionSequenceDefinition, "D", wait("d1")))))


def names(states: list[NodeState]) -> list[str]:
    return [state.name for state in states]


def layout(tree: BehaviorTree) -> list[tuple[str, list[str]]]:
    return [(tree.path_of(state), names(state.children)) for state in tree]


def assert_consistent(tree: BehaviorTree) -> None:
    """States mirror definitions child for child, parents point back, every node is registered."""
    states = list(tree)
    assert len(states) == len(tree) == len({state.id for state in states})
    for state in states:
        assert [child.definition for child in state.children] == state.definition.children
        assert all(child.definition is definition for child, definition
                   in zip(state.children, state.definition.children))
        assert all(child.parent is state for child in state.children)
        assert tree.node(state.id) is state
    assert list(tree.root.definition.walk()) == [state.definition for state in states]


def test_every_node_gets_a_unique_id(tree: BehaviorTree) -> None:
    assert len(tree) == 9
    assert_consistent(tree)


def test_ids_come_from_the_given_allocator() -> None:
    ids = iter([100, 205, 307])
    tree = BehaviorTree(group(ActionSequenceDefinition, "r", wait("x"), wait("y")),
                        new_id=lambda: next(ids))
    assert [state.id for state in tree] == [100, 205, 307]


def test_each_state_is_of_its_registered_type(tree: BehaviorTree) -> None:
    assert all(type(state) is by_json_type(state.definition.json_type).state_class
               for state in tree)


def test_states_carry_the_tree_role() -> None:
    tree = BehaviorTree(group(ActionSequenceDefinition, "r", wait("x")), role=ReplicaRole.OPERATOR)
    assert {state.role for state in tree} == {ReplicaRole.OPERATOR}
    with pytest.raises(OwnershipError):
        tree.leaves()[0].is_executing = True  # type: ignore[attr-defined]


def test_an_unknown_id_is_an_error(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError, match="no node with id 999"):
        tree.node(999)


def test_leaves_come_in_depth_first_order(tree: BehaviorTree) -> None:
    assert names(tree.leaves()) == ["a1", "a2", "b", "c1", "d1"]


def test_find_by_path_and_path_of_agree(tree: BehaviorTree) -> None:
    d1 = tree.find("/C/D/d1")
    assert d1.name == "d1"
    assert tree.path_of(d1) == "/C/D/d1"
    assert tree.find("/") is tree.root and tree.path_of(tree.root) == "/"


def test_find_error_lists_the_children_where_the_path_broke(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError, match=r"no node 'a3' under '/A' \(path '/A/a3'\); "
                                                "children: 'a1', 'a2'"):
        tree.find("/A/a3")


def test_find_below_a_leaf_says_it_has_no_children(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError, match="children: none"):
        tree.find("/b/x")


def test_insert_puts_the_node_at_the_index_in_both_trees(tree: BehaviorTree) -> None:
    state = tree.insert(wait("new"), tree.find("/A"), 1)
    assert names(tree.find("/A").children) == ["a1", "new", "a2"]
    assert state.parent is tree.find("/A")
    assert_consistent(tree)


def test_insert_at_the_end_and_at_the_start(tree: BehaviorTree) -> None:
    tree.insert(wait("last"), tree.root, 3)
    tree.insert(wait("first"), tree.root, 0)
    assert names(tree.root.children) == ["first", "A", "b", "C", "last"]
    assert_consistent(tree)


def test_insert_builds_states_for_a_whole_subtree_with_new_ids(tree: BehaviorTree) -> None:
    before = {state.id for state in tree}
    tree.insert(group(ActionSequenceDefinition, "E", wait("e1"), wait("e2")), tree.root, 0)
    added = {state.id for state in tree} - before
    assert len(added) == 3
    assert names(tree.leaves())[:2] == ["e1", "e2"]
    assert_consistent(tree)


@pytest.mark.parametrize("index", [-1, 4])
def test_insert_checks_the_index_and_changes_nothing(tree: BehaviorTree, index: int) -> None:
    before = layout(tree)
    with pytest.raises(BehaviorTreeError,
                       match=f"index {index} out of range for 'root' \\(0..3\\)"):
        tree.insert(wait("x"), tree.root, index)
    assert layout(tree) == before
    assert len(tree) == 9


def test_a_leaf_cannot_get_children(tree: BehaviorTree) -> None:
    before = layout(tree)
    with pytest.raises(BehaviorTreeError, match="'b' is a WaitActionDefinition, a leaf"):
        tree.insert(wait("x"), tree.find("/b"), 0)
    assert layout(tree) == before


def test_inserting_a_definition_already_in_the_tree_raises(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError):
        tree.insert(tree.find("/b").definition, tree.find("/A"), 0)


def test_remove_deletes_the_subtree_and_its_ids(tree: BehaviorTree) -> None:
    removed = tree.find("/C")
    gone = [state.id for state in removed.walk()]
    tree.remove(removed)
    assert names(tree.root.children) == ["A", "b"]
    assert len(tree) == 5
    for node_id in gone:
        with pytest.raises(BehaviorTreeError):
            tree.node(node_id)
    assert removed.parent is None
    assert_consistent(tree)


def test_removing_the_root_raises(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError, match="the root cannot be removed"):
        tree.remove(tree.root)
    assert len(tree) == 9


def test_removing_a_node_twice_raises(tree: BehaviorTree) -> None:
    b = tree.find("/b")
    tree.remove(b)
    with pytest.raises(BehaviorTreeError, match="is not in this tree"):
        tree.remove(b)


def test_move_reattaches_under_another_parent(tree: BehaviorTree) -> None:
    a2 = tree.find("/A/a2")
    tree.move(a2, tree.find("/C/D"), 0)
    assert names(tree.find("/C/D").children) == ["a2", "d1"]
    assert a2.parent is tree.find("/C/D")
    assert names(tree.leaves()) == ["a1", "b", "c1", "a2", "d1"]
    assert_consistent(tree)


@pytest.mark.parametrize("index, order", [(0, ["b", "A", "C"]), (3, ["A", "C", "b"]),
                                          (2, ["A", "b", "C"]), (1, ["A", "b", "C"])])
def test_move_within_the_same_parent_counts_the_index_before_the_move(
        tree: BehaviorTree, index: int, order: list[str]) -> None:
    tree.move(tree.find("/b"), tree.root, index)
    assert names(tree.root.children) == order
    assert_consistent(tree)


def test_moving_a_node_under_its_own_descendant_raises_and_changes_nothing(
        tree: BehaviorTree) -> None:
    before = layout(tree)
    with pytest.raises(BehaviorTreeError, match="cannot move 'C' under itself"):
        tree.move(tree.find("/C"), tree.find("/C/D"), 0)
    with pytest.raises(BehaviorTreeError, match="under itself"):
        tree.move(tree.find("/C"), tree.find("/C"), 0)
    assert layout(tree) == before
    assert_consistent(tree)


def test_moving_the_root_raises(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError, match="root cannot be removed or moved"):
        tree.move(tree.root, tree.find("/A"), 0)


def test_moving_under_a_leaf_raises_and_changes_nothing(tree: BehaviorTree) -> None:
    before = layout(tree)
    with pytest.raises(BehaviorTreeError, match="leaves have no children"):
        tree.move(tree.find("/A/a1"), tree.find("/b"), 0)
    assert layout(tree) == before


@pytest.mark.parametrize("index", [-1, 3])
def test_moving_to_a_bad_index_raises_and_changes_nothing(tree: BehaviorTree, index: int) -> None:
    before = layout(tree)
    with pytest.raises(BehaviorTreeError, match="out of range"):
        tree.move(tree.find("/A/a1"), tree.find("/C"), index)
    assert layout(tree) == before


def test_a_bad_move_index_is_reported_as_given(tree: BehaviorTree) -> None:
    with pytest.raises(BehaviorTreeError, match=r"index 5 out of range for 'root' \(0..3\)"):
        tree.move(tree.find("/A"), tree.root, 5)


def test_a_node_of_another_tree_cannot_be_moved_here(tree: BehaviorTree) -> None:
    other = BehaviorTree(group(ActionSequenceDefinition, "r", wait("x")))
    with pytest.raises(BehaviorTreeError, match="not in this tree"):
        tree.move(other.leaves()[0], tree.root, 0)
    with pytest.raises(BehaviorTreeError, match="not in this tree"):
        tree.insert(wait("y"), other.root, 0)
