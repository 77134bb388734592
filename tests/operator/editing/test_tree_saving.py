"""Saving the replica's tree: edits land in the files they belong to, and the files validate."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from operator_ui.editing.tree_editor import AFTER, BEFORE, TreeEditor
from operator_ui.editing.tree_saving import save_replica_tree

from behaviors.cli.behaviors_command import main as behaviors_command
from behaviors.errors import BehaviorTreeError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.sync.tree_replica import TreeReplica

TREE = "door/DoorTraversal.json"
BRANCH = "door/LeftPushDoor.json"


@pytest.fixture
def library(tmp_path: Path) -> BehaviorLibrary:
    shutil.copytree(BehaviorLibrary().root, tmp_path / "library")
    return BehaviorLibrary(tmp_path / "library")


@pytest.fixture
def replica(library: BehaviorLibrary) -> TreeReplica:
    replica = TreeReplica(ReplicaRole.OPERATOR)
    replica.replace_root(BehaviorFileLoader(library).load(TREE).root)
    return replica


def branch_leaves(replica: TreeReplica) -> list[str]:
    assert replica.tree is not None
    branch = next(state for state in replica.tree if state.name == BRANCH)
    return [str(leaf.name) for leaf in branch.definition.leaves()]


def test_insert_move_and_delete_save_into_the_subtree_file_and_validate(
    replica: TreeReplica, library: BehaviorLibrary
) -> None:
    assert replica.tree is not None
    editor = TreeEditor(replica)
    first, second, third = branch_leaves(replica)[:3]
    in_branch = {
        str(state.name): state.id
        for state in replica.tree
        if replica.tree.path_of(state).count(BRANCH) and state.definition.is_leaf
    }
    editor.insert(WaitActionDefinition(name="Settle"), in_branch[first], AFTER)
    editor.move(in_branch[third], in_branch[first], BEFORE)
    editor.delete(in_branch[second])
    root_file = (library.root / TREE).read_bytes()

    changed, problems = save_replica_tree(replica, library)

    assert changed == [library.root / BRANCH] and problems == []
    assert (library.root / TREE).read_bytes() == root_file  # the reference is unchanged
    saved = BehaviorFileLoader(library).load(BRANCH)
    leaves = [str(leaf.name) for leaf in saved.root.leaves()]
    assert leaves[:3] == [third, first, "Settle"] and second not in leaves
    assert behaviors_command(["validate", "--library", str(library.root), TREE, BRANCH]) == 0


def test_save_as_writes_a_new_file_that_loads_the_same_and_a_bad_name_writes_nothing(
    replica: TreeReplica, library: BehaviorLibrary
) -> None:
    changed, problems = save_replica_tree(replica, library, "door/MyDoor.json")
    assert changed == [library.root / "door/MyDoor.json"] and problems == []
    mine = BehaviorFileLoader(library).load("door/MyDoor.json").root
    original = BehaviorFileLoader(library).load(TREE).root
    assert [node.values() for node in mine.walk()][1:] == [
        node.values() for node in original.walk()
    ][1:]
    before = sorted(library.root.rglob("*.json"))
    with pytest.raises(BehaviorTreeError, match="must be a library path ending in .json"):
        save_replica_tree(replica, library, "MyDoor")
    assert sorted(library.root.rglob("*.json")) == before
