"""The tree reports what changed: topology edits, definition writes and new status values."""

from __future__ import annotations

from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.tree.behavior_tree import BehaviorTree


def tree() -> BehaviorTree:
    root = ActionSequenceDefinition(name="root")
    root.children = [WaitActionDefinition(name="a"), WaitActionDefinition(name="b")]
    return BehaviorTree(root, ReplicaRole.ROBOT)


def test_every_topology_edit_is_counted() -> None:
    the_tree = tree()
    a, b = the_tree.root.children
    counts = [the_tree.changes.topology]
    the_tree.insert(WaitActionDefinition(name="c"), the_tree.root, 0)
    counts.append(the_tree.changes.topology)
    the_tree.move(a, the_tree.root, 3)
    counts.append(the_tree.changes.topology)
    the_tree.remove(b)
    counts.append(the_tree.changes.topology)
    assert counts == sorted(set(counts))  # each edit counted, none missed


def test_definition_writes_and_winning_merges_are_reported_with_the_node() -> None:
    the_tree = tree()
    a, b = the_tree.root.children
    changed = the_tree.changes.watch()
    before = the_tree.changes.definitions

    a.definition.notes = "edited"
    assert changed == {a.id}
    changed.clear()
    assert not b.definition.merge_field("notes", "old", LastModified())  # loses: not reported
    assert changed == set()
    assert b.definition.merge_field("notes", "new", LastModified(5, 1.0, 7))
    assert changed == {b.id} and the_tree.changes.definitions == before + 2


def test_only_new_status_values_are_reported() -> None:
    the_tree = tree()
    a = the_tree.root.children[0]
    changed = the_tree.changes.watch()

    a.is_executing = False  # its value already
    assert changed == set()
    a.is_executing = True
    assert changed == {a.id}


def test_nodes_inserted_or_laid_out_again_report_to_the_tree_they_are_in() -> None:
    the_tree = tree()
    changed = the_tree.changes.watch()
    inserted = the_tree.insert(WaitActionDefinition(name="c"), the_tree.root, 0)
    inserted.definition.wait_duration = 2.0
    assert changed == {inserted.id}
    changed.clear()

    children_of = {state.id: [child.id for child in state.children] for state in the_tree}
    states = {state.id: state for state in the_tree}
    new_ids = iter(range(100, 200))
    other = BehaviorTree.from_states(
        the_tree.root, children_of, states, ReplicaRole.ROBOT, new_ids.__next__
    )
    moved = other.changes.watch()
    inserted.definition.notes = "in the other tree now"
    assert moved == {inserted.id} and changed == set()
