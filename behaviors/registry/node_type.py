"""One registry row: everything that identifies a node type."""

from __future__ import annotations

from dataclasses import dataclass

from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState


@dataclass(frozen=True)
class NodeType:
    """A node type: JSON name, wire byte, and its shared classes.

    The robot's executor table and the operator's widget table are keyed by ``json_type`` too, and
    their files share ``stem`` with the definition and state files.

    Attributes:
        json_type: the ``"type"`` string in behavior files, e.g. ``WaitActionDefinition``.
        type_byte: the node type's number in the tree message's type table.
        definition_class: the authored part.
        state_class: the runtime part.
    """

    json_type: str
    type_byte: int
    definition_class: type[NodeDefinition]
    state_class: type[NodeState]

    @property
    def stem(self) -> str:
        """The file stem shared by the node type's four parts, e.g. ``wait_action``."""
        return self.definition_class.stem

    @property
    def is_leaf(self) -> bool:
        """Whether nodes of this type execute (leaves) or group children."""
        return self.definition_class.is_leaf
