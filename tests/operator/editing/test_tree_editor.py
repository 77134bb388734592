"""TreeEditor: every edit goes through the replica, and this operator's edits undo and redo."""

from __future__ import annotations

import pytest
from operator_ui.editing.tree_editor import AFTER, BEFORE, INSIDE, TreeEditor

from behaviors.errors import BehaviorTreeError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.sync.tree_replica import TreeReplica


def names(replica: TreeReplica) -> list[str]:
    assert replica.tree is not None
    return [replica.tree.path_of(state) for state in replica.tree]


@pytest.fixture
def replica() -> TreeReplica:
    root = ActionSequenceDefinition(name="root")
    group = ActionSequenceDefinition(name="group")
    group.children = [WaitActionDefinition(name="inner")]
    root.children = [WaitActionDefinition(name="a"), WaitActionDefinition(name="b"), group]
    replica = TreeReplica(ReplicaRole.OPERATOR)
    replica.replace_root(root)
    return replica


def node_id(replica: TreeReplica, path: str) -> int:
    assert replica.tree is not None
    return replica.tree.find(path).id


def test_insert_before_after_and_inside_then_undo_and_redo(replica: TreeReplica) -> None:
    editor = TreeEditor(replica)
    editor.insert(WaitActionDefinition(name="x"), node_id(replica, "/a"), BEFORE)
    editor.insert(WaitActionDefinition(name="y"), node_id(replica, "/a"), AFTER)
    editor.insert(WaitActionDefinition(name="z"), node_id(replica, "/group"), INSIDE)
    assert names(replica) == ["/", "/x", "/a", "/y", "/b", "/group", "/group/inner", "/group/z"]
    editor.undo()
    editor.undo()
    assert names(replica) == ["/", "/x", "/a", "/b", "/group", "/group/inner"]
    editor.redo()
    assert "/y" in names(replica)


def test_deleted_subtree_comes_back_on_undo_and_later_edits_follow_its_new_ids(
    replica: TreeReplica,
) -> None:
    editor = TreeEditor(replica)
    inner = node_id(replica, "/group/inner")
    editor.set_field(inner, "waitDuration", 4.0)
    editor.delete(node_id(replica, "/group"))
    assert names(replica) == ["/", "/a", "/b"]
    editor.undo()
    assert names(replica) == ["/", "/a", "/b", "/group", "/group/inner"]
    assert replica.tree is not None
    assert replica.tree.find("/group/inner").definition.wait_duration == 4.0
    editor.undo()  # the field edit, on the node as it was remade
    assert replica.tree.find("/group/inner").definition.wait_duration == 1.0
    editor.redo()
    editor.redo()
    assert names(replica) == ["/", "/a", "/b"]


def test_moves_by_keyboard_operations_and_their_undo(replica: TreeReplica) -> None:
    editor = TreeEditor(replica)
    b = node_id(replica, "/b")
    editor.move_up(b)
    assert names(replica)[1:3] == ["/b", "/a"]
    editor.move_down(b)
    editor.move_down(b)
    assert names(replica)[1:] == ["/a", "/group", "/group/inner", "/b"]
    editor.indent(b)
    assert names(replica)[-1] == "/group/b"
    editor.outdent(b)
    assert names(replica)[-1] == "/b"
    for _ in range(5):
        editor.undo()
    assert names(replica) == ["/", "/a", "/b", "/group", "/group/inner"]


def test_refused_edits_say_why_and_change_nothing(replica: TreeReplica) -> None:
    editor = TreeEditor(replica)
    before = names(replica)
    with pytest.raises(BehaviorTreeError, match="already first"):
        editor.move_up(node_id(replica, "/a"))
    with pytest.raises(BehaviorTreeError, match="control node"):
        editor.indent(node_id(replica, "/a"))
    with pytest.raises(BehaviorTreeError, match="root has no siblings"):
        editor.insert(WaitActionDefinition(name="w"), node_id(replica, "/"), AFTER)
    with pytest.raises(BehaviorTreeError, match="leaf"):
        editor.insert(WaitActionDefinition(name="w"), node_id(replica, "/a"), INSIDE)
    with pytest.raises(BehaviorTreeError, match="nothing to undo"):
        editor.undo()
    assert names(replica) == before
