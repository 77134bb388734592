"""A tree of node states over a tree of definitions: ids, topology edits, leaf order."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from functools import partial
from itertools import count

from behaviors.errors import BehaviorTreeError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState
from behaviors.registry.node_registry import by_json_type
from behaviors.tree.tree_changes import TreeChanges


class BehaviorTree:
    """The runtime tree of one replica.

    Every topology edit goes through this class, which keeps each state's ``children`` and its
    definition's ``children`` in the same order, so saving and executing see the same tree.

    Args:
        root: the root definition; states are built for it and every node below it.
        role: the replica's role, checked on writes of robot-owned status.
        new_id: allocates node ids; the default counts from 1 (replication supplies ids that are
            unique across replicas).

    Attributes:
        changes: what changed and where, reported by hooks on every node of the tree.
    """

    def __init__(
        self,
        root: NodeDefinition,
        role: ReplicaRole = ReplicaRole.ROBOT,
        new_id: Callable[[], int] | None = None,
    ) -> None:
        self.role = role
        self._new_id = new_id or count(1).__next__
        self._by_id: dict[int, NodeState] = {}
        self.changes = TreeChanges()
        self.root = self.build(root)

    def build(self, definition: NodeDefinition, parent: NodeState | None = None) -> NodeState:
        """States for a definition and everything below it, registered in this tree."""
        state = by_json_type(definition.json_type).state_class(
            definition, self._new_id(), self.role
        )
        state.parent = parent
        self._by_id[state.id] = state
        self._hook(state)
        state.children = [self.build(child, state) for child in definition.children]
        self.changes.topology_changed()
        return state

    def _hook(self, state: NodeState) -> None:
        """Have the node's writes reported to ``changes``."""
        state.on_write = partial(self.changes.status_written, state.id)
        state.definition.on_write = partial(self.changes.definition_written, state.id)

    @classmethod
    def from_states(
        cls,
        root: NodeState,
        children_of: Mapping[int, list[int]],
        states: Mapping[int, NodeState],
        role: ReplicaRole,
        new_id: Callable[[], int],
    ) -> BehaviorTree:
        """A tree of existing states laid out as ``children_of`` (see ``relayout``)."""
        tree = cls.__new__(cls)
        tree.role = role
        tree._new_id = new_id
        tree.changes = TreeChanges()
        tree.relayout(root, children_of, states)
        return tree

    def relayout(
        self,
        root: NodeState,
        children_of: Mapping[int, list[int]],
        states: Mapping[int, NodeState],
    ) -> None:
        """Take a whole new topology at once (replication applies merged trees this way).

        States are kept, not rebuilt, so whatever refers to a node (an executor, a widget)
        survives being moved; every node not in ``children_of`` leaves the tree.

        Args:
            root: the root state.
            children_of: node id -> child ids, for every node of the tree.
            states: node id -> state, including every id in ``children_of``.
        """
        self.root = root
        root.parent = None
        self._by_id = {node_id: states[node_id] for node_id in children_of}
        self.changes.topology_changed()
        for node_id, children in children_of.items():
            state = states[node_id]
            self._hook(state)
            state.children = [states[child] for child in children]
            state.definition.children = [child.definition for child in state.children]
            for child in state.children:
                child.parent = state

    def __contains__(self, node_id: object) -> bool:
        return node_id in self._by_id

    def __iter__(self) -> Iterator[NodeState]:
        return self.root.walk()

    def __len__(self) -> int:
        return len(self._by_id)

    def node(self, node_id: int) -> NodeState:
        """The state with an id."""
        try:
            return self._by_id[node_id]
        except KeyError:
            raise BehaviorTreeError(f"no node with id {node_id} in the tree") from None

    def leaves(self) -> list[NodeState]:
        """The leaves in depth-first order: the one big sequence execution walks."""
        return [state for state in self if state.definition.is_leaf]

    def path_of(self, state: NodeState) -> str:
        """``/`` followed by the names below the root joined by ``/``; ``/`` for the root."""
        names = []
        while state.parent is not None:
            names.append(state.name)
            state = state.parent
        return "/" + "/".join(reversed(names))

    def find(self, path: str) -> NodeState:
        """The node at a path such as ``/Approach door/Head up``; the error lists the choices."""
        state = self.root
        for name in [part for part in path.split("/") if part]:
            match = next((child for child in state.children if child.name == name), None)
            if match is None:
                choices = ", ".join(repr(child.name) for child in state.children) or "none"
                raise BehaviorTreeError(
                    f"no node '{name}' under '{self.path_of(state)}' "
                    f"(path {path!r}); children: {choices}"
                )
            state = match
        return state

    def insert(self, definition: NodeDefinition, parent: NodeState, index: int) -> NodeState:
        """Add a new subtree as child ``index`` of ``parent``."""
        self._check_can_hold(parent, index)
        in_tree = {id(state.definition) for state in self}
        if any(id(node) in in_tree for node in definition.walk()):
            raise BehaviorTreeError(
                f"'{definition.name}' (or a node below it) is already in the tree; move it, or "
                "insert a copy"
            )
        state = self.build(definition, parent)
        parent.children.insert(index, state)
        parent.definition.children.insert(index, definition)
        return state

    def remove(self, state: NodeState) -> None:
        """Delete a node and everything below it; the root cannot be removed."""
        parent = self._parent_in_tree(state)
        index = parent.children.index(state)
        del parent.children[index]
        del parent.definition.children[index]
        for gone in state.walk():
            del self._by_id[gone.id]
        state.parent = None
        self.changes.topology_changed()

    def move(self, state: NodeState, new_parent: NodeState, index: int) -> None:
        """Re-attach a node under another parent (or reorder it), refusing cycles."""
        parent = self._parent_in_tree(state)
        if any(ancestor is state for ancestor in self._lineage(new_parent)):
            raise BehaviorTreeError(
                f"cannot move '{state.name}' under itself ('{new_parent.name}' is below it)"
            )
        self._check_can_hold(new_parent, index)
        old_index = parent.children.index(state)
        if new_parent is parent and index > old_index:
            index -= 1  # the index counted the node's own old slot
        del parent.children[old_index]
        del parent.definition.children[old_index]
        new_parent.children.insert(index, state)
        new_parent.definition.children.insert(index, state.definition)
        state.parent = new_parent
        self.changes.topology_changed()

    def _lineage(self, state: NodeState) -> Iterator[NodeState]:
        current: NodeState | None = state
        while current is not None:
            yield current
            current = current.parent

    def _parent_in_tree(self, state: NodeState) -> NodeState:
        if self._by_id.get(state.id) is not state:
            raise BehaviorTreeError(f"'{state.name}' (id {state.id}) is not in this tree")
        if state.parent is None:
            raise BehaviorTreeError("the root cannot be removed or moved; load another tree")
        return state.parent

    def _check_can_hold(self, parent: NodeState, index: int) -> None:
        """Whether ``parent`` may take a child at ``index``, counted before any removal."""
        if self._by_id.get(parent.id) is not parent:
            raise BehaviorTreeError(f"parent '{parent.name}' (id {parent.id}) is not in this tree")
        if parent.definition.is_leaf:
            raise BehaviorTreeError(
                f"'{parent.name}' is a {parent.definition.json_type}, a leaf; "
                "leaves have no children"
            )
        size = len(parent.children)
        if not 0 <= index <= size:
            raise BehaviorTreeError(f"index {index} out of range for '{parent.name}' (0..{size})")
