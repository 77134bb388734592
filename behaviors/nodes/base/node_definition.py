"""The persisted, authored part of every node: name, notes, children, parameters."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any, ClassVar

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.field_holder import FieldHolder
from behaviors.fields.field_spec import FieldSpec
from behaviors.fields.modification_stamper import UNREPLICATED, ModificationStamper
from behaviors.values.record import lcm_class
from behaviors.values.scalar_types import Text
from behaviors.values.value_error import InvalidValueError


class NodeDefinition(FieldHolder):
    """Authored content of one node, as bidirectional fields, plus its child definitions.

    Subclasses declare ``json_type``, its ``wire_type_byte`` (the node type's number on the
    wire: append, never renumber), ``stem`` (shared by the four files of the node type) and
    their parameters as ``FieldSpec`` class attributes; JSON and LCM conversion follow from the
    declarations. The node registry is built from these classes; they never import it.

    Attributes:
        children: child definitions in order.
        file_reference: the library path this subtree was loaded from when it came from a
            ``{"file": ...}`` reference, so it saves back to its own file; None otherwise.
    """

    json_type: ClassVar[str] = ""
    wire_type_byte: ClassVar[int] = 0
    stem: ClassVar[str] = ""
    is_leaf: ClassVar[bool] = False

    name = FieldSpec("name", Text(), "", "the node's name; a file's root is named by its path")
    notes = FieldSpec("notes", Text(), "", "free text for people")

    def __init__(self, stamper: ModificationStamper = UNREPLICATED, **values: Any) -> None:
        super().__init__(stamper, **values)
        self.children: list[NodeDefinition] = []
        self.file_reference: str | None = None

    @classmethod
    def lcm_type_name(cls) -> str:
        """Name of the LCM struct carrying this definition, e.g. ``wait_action_definition_t``."""
        return cls.stem + "_definition_t"

    @classmethod
    def type_byte(cls) -> int:
        """The node type's byte, carried in every payload."""
        return cls.wire_type_byte

    @classmethod
    def check_type_byte(cls, message: Any) -> None:
        """Refuse a payload of another node type whose struct has the same fields as ours.

        LCM's fingerprint hashes field names and types, not struct names, so definitions with
        the same fields (a sequence and a fallback) decode each other's bytes; the byte tells.
        """
        if message.type_byte != cls.type_byte():
            other = next(
                (
                    kind.json_type
                    for kind in _node_definition_classes()
                    if kind.wire_type_byte == message.type_byte
                ),
                f"unknown type byte {message.type_byte}",
            )
            raise InvalidValueError(f"payload is a {other}, not a {cls.json_type}")

    def copy(self, stamper: ModificationStamper = UNREPLICATED) -> NodeDefinition:
        """The same fields and records in a new definition without children."""
        fields: dict[str, Any] = {
            name: BidirectionalField(field.value, field.modified)  # type: ignore[union-attr]
            for name, field in self.fields.items()
        }
        return type(self)(stamper, decoded_fields=fields)

    def walk(self) -> Iterator[NodeDefinition]:
        """This node and every node below it, depth first."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))

    def leaves(self) -> Iterator[NodeDefinition]:
        """The leaves below this node (or this node if it is one), depth first."""
        return (node for node in self.walk() if node.is_leaf)

    def to_lcm(self) -> Any:
        """The LCM message of this definition (children travel as topology, not here)."""
        message = lcm_class(self.lcm_type_name())()
        message.type_byte = self.type_byte()
        self.write_lcm(message)
        return message

    @classmethod
    def from_lcm(cls, message: Any, stamper: ModificationStamper = UNREPLICATED) -> NodeDefinition:
        """A definition from its LCM message; raises InvalidValueError naming the field."""
        cls.check_type_byte(message)
        values, records = cls.read_lcm(message)
        fields: dict[str, Any] = {
            name: BidirectionalField(value, records[name]) for name, value in values.items()
        }
        return cls(stamper, decoded_fields=fields)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(name={self.name!r}, children={len(self.children)})"


def _node_definition_classes() -> Iterator[type[NodeDefinition]]:
    """Every node type's definition class loaded so far (those with a JSON type)."""
    stack = list(NodeDefinition.__subclasses__())
    while stack:
        kind = stack.pop()
        stack.extend(kind.__subclasses__())
        if kind.json_type:
            yield kind
