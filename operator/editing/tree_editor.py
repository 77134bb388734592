"""Every edit the operator app makes to the tree, as calls on the replica, with undo and redo."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from behaviors.errors import BehaviorTreeError
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState
from behaviors.sync.tree_replica import TreeReplica

BEFORE, AFTER, INSIDE = "before", "after", "inside"


def copy_subtree(definition: NodeDefinition) -> NodeDefinition:
    """A detached copy of a definition and everything below it (file references kept)."""
    duplicate = definition.copy()
    duplicate.file_reference = definition.file_reference
    duplicate.children = [copy_subtree(child) for child in definition.children]
    return duplicate


@dataclass
class _Edit:
    """One undoable edit; ``ids`` are the node ids it touched, remapped when nodes are remade."""

    kind: str
    ids: list[int]
    parent_id: int = 0
    index: int = 0
    to_parent_id: int = 0
    to_index: int = 0
    json_name: str = ""
    before: Any = None
    after: Any = None
    subtree: NodeDefinition | None = None
    remapped: dict[int, int] = field(default_factory=dict)


class TreeEditor:
    """Edits through the replica (so they reach the robot and every operator), undoable.

    Undo and redo cover this operator's own edits only. A subtree that was deleted and is
    restored by undo comes back with new node ids; later history entries follow the new ids.

    Args:
        replica: the operator's tree replica.
    """

    def __init__(self, replica: TreeReplica) -> None:
        self.replica = replica
        self._undo: list[_Edit] = []
        self._redo: list[_Edit] = []
        self._id_map: dict[int, int] = {}

    @property
    def can_undo(self) -> bool:
        """Whether there is an edit to undo."""
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        """Whether there is an undone edit to redo."""
        return bool(self._redo)

    # ------------------------------------------------------------------ edits

    def set_field(self, node_id: int, json_name: str, value: Any) -> None:
        """Write one definition field."""
        before = self.replica.node(node_id).definition.values()[json_name]
        self.replica.set_field(node_id, json_name, value)
        after = self.replica.node(node_id).definition.values()[json_name]
        if before != after:
            self._record(_Edit("set", [node_id], json_name=json_name, before=before, after=after))

    def set_execution(self, json_name: str, value: Any) -> None:
        """Write one of the root's execution fields (not part of undo: it mirrors the robot)."""
        self.replica.set_execution(json_name, value)

    def rename(self, node_id: int, name: str) -> None:
        """Rename a node."""
        self.set_field(node_id, "name", name)

    def insert(self, definition: NodeDefinition, anchor_id: int, where: str) -> NodeState:
        """Add a subtree before, after or inside (as the last child of) a node."""
        parent_id, index = self._slot(anchor_id, where)
        state = self.replica.insert(definition, parent_id, index)
        kept = copy_subtree(definition)
        self._record(_Edit("insert", _ids(state), parent_id, index, subtree=kept))
        return state

    def delete(self, node_id: int) -> None:
        """Delete a node and everything below it."""
        state = self.replica.node(node_id)
        parent = self._parent(state)
        index = parent.children.index(state)
        kept = copy_subtree(state.definition)
        edit = _Edit("delete", _ids(state), parent.id, index, subtree=kept)
        self.replica.remove(node_id)
        self._record(edit)

    def move(self, node_id: int, anchor_id: int, where: str) -> None:
        """Move a node before, after or inside another."""
        state = self.replica.node(node_id)
        parent = self._parent(state)
        from_index = parent.children.index(state)
        to_parent_id, to_index = self._slot(anchor_id, where)
        self.replica.move(node_id, to_parent_id, to_index)
        after_parent = self._parent(state)
        self._record(
            _Edit(
                "move",
                [node_id],
                parent.id,
                from_index,
                after_parent.id,
                after_parent.children.index(state),
            )
        )

    def move_up(self, node_id: int) -> None:
        """Swap a node with the sibling before it."""
        state = self.replica.node(node_id)
        siblings = self._parent(state).children
        index = siblings.index(state)
        if index == 0:
            raise BehaviorTreeError(f"'{state.name}' is already first among its siblings")
        self.move(node_id, siblings[index - 1].id, BEFORE)

    def move_down(self, node_id: int) -> None:
        """Swap a node with the sibling after it."""
        state = self.replica.node(node_id)
        siblings = self._parent(state).children
        index = siblings.index(state)
        if index == len(siblings) - 1:
            raise BehaviorTreeError(f"'{state.name}' is already last among its siblings")
        self.move(node_id, siblings[index + 1].id, AFTER)

    def indent(self, node_id: int) -> None:
        """Make a node the last child of the sibling before it (which must hold children)."""
        state = self.replica.node(node_id)
        siblings = self._parent(state).children
        index = siblings.index(state)
        if index == 0 or siblings[index - 1].definition.is_leaf:
            raise BehaviorTreeError(
                f"'{state.name}' can be indented only under a control node just before it"
            )
        self.move(node_id, siblings[index - 1].id, INSIDE)

    def outdent(self, node_id: int) -> None:
        """Make a node the sibling after its parent."""
        state = self.replica.node(node_id)
        parent = self._parent(state)
        if parent.parent is None:
            raise BehaviorTreeError(f"'{state.name}' is already directly under the root")
        self.move(node_id, parent.id, AFTER)

    # ------------------------------------------------------------------ undo / redo

    def undo(self) -> None:
        """Revert this operator's latest edit."""
        if not self._undo:
            raise BehaviorTreeError("nothing to undo")
        edit = self._undo.pop()
        self._apply(edit, reverse=True)
        self._redo.append(edit)

    def redo(self) -> None:
        """Apply the latest undone edit again."""
        if not self._redo:
            raise BehaviorTreeError("nothing to redo")
        edit = self._redo.pop()
        self._apply(edit, reverse=False)
        self._undo.append(edit)

    def _apply(self, edit: _Edit, reverse: bool) -> None:
        ids = [self._id_map.get(node_id, node_id) for node_id in edit.ids]
        parent_id = self._id_map.get(edit.parent_id, edit.parent_id)
        to_parent_id = self._id_map.get(edit.to_parent_id, edit.to_parent_id)
        if edit.kind == "set":
            self.replica.set_field(ids[0], edit.json_name, edit.before if reverse else edit.after)
        elif edit.kind == "move":
            if reverse:
                self._place(ids[0], parent_id, edit.index)
            else:
                self._place(ids[0], to_parent_id, edit.to_index)
        elif (edit.kind == "insert") == reverse:  # undo an insert, redo a delete
            self.replica.remove(ids[0])
        else:  # undo a delete, redo an insert: the subtree again, with new ids
            assert edit.subtree is not None
            state = self.replica.insert(copy_subtree(edit.subtree), parent_id, edit.index)
            for old, current, new in zip(edit.ids, ids, _ids(state)):
                for key, value in list(self._id_map.items()):
                    if value == current:
                        self._id_map[key] = new
                self._id_map[old] = self._id_map[current] = new

    def _place(self, node_id: int, parent_id: int, index: int) -> None:
        """Move a node so that it ends up at ``index`` among ``parent_id``'s children."""
        state = self.replica.node(node_id)
        parent = self.replica.node(parent_id)
        same = state.parent is parent and parent.children.index(state) < index
        self.replica.move(node_id, parent_id, index + 1 if same else index)

    def _record(self, edit: _Edit) -> None:
        self._undo.append(edit)
        self._redo.clear()

    # ------------------------------------------------------------------ helpers

    def _slot(self, anchor_id: int, where: str) -> tuple[int, int]:
        anchor = self.replica.node(anchor_id)
        if where == INSIDE:
            return anchor.id, len(anchor.children)
        if where not in (BEFORE, AFTER):
            raise BehaviorTreeError(f"where must be {BEFORE}, {AFTER} or {INSIDE}, not {where!r}")
        parent = self._parent(anchor)
        index = parent.children.index(anchor)
        return parent.id, index + (1 if where == AFTER else 0)

    @staticmethod
    def _parent(state: NodeState) -> NodeState:
        if state.parent is None:
            raise BehaviorTreeError(
                "the root has no siblings: insert inside it, or load another tree"
            )
        return state.parent


def _ids(state: NodeState) -> list[int]:
    return [node.id for node in state.walk()]
