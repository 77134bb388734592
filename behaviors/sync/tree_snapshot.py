"""One replica's published tree as plain, validated objects: what the codec reads and writes."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.sync.node_location import NodeLocation


class NodeHeader(NamedTuple):
    """What every publication says about every node of the sender.

    Attributes:
        node_id: the node.
        type_byte: its registry type byte.
        location: its location register (parent, position, record).
        content_hash: hash of its definition's field records (see ``content_hash``).
        status_version: the robot's count of status changes of this node.
        needs_full_data: the sender asks its peers for this node's full payload.
    """

    node_id: int
    type_byte: int
    location: NodeLocation
    content_hash: int
    status_version: int
    needs_full_data: bool = False


class NodePayload:
    """The full typed payload of one node.

    A received payload keeps its checked field values and records and builds a definition
    object only when one is asked for: merging into a node the replica has needs only the
    values and records (``writes``), and most payloads a replica receives are of such nodes.

    Args:
        definition: the definition with its field records, detached from any tree.
        status: JSON name -> value of each robot-owned status field.

    Attributes:
        status: JSON name -> value of each robot-owned status field.
    """

    __slots__ = ("_definition", "_definition_class", "_values", "_records", "status")

    def __init__(self, definition: NodeDefinition, status: dict[str, Any]) -> None:
        self._definition: NodeDefinition | None = definition
        self._definition_class: type[NodeDefinition] = type(definition)
        self._values: dict[str, Any] = {}
        self._records: dict[str, LastModified] = {}
        self.status = status

    @classmethod
    def decoded(
        cls,
        definition_class: type[NodeDefinition],
        values: dict[str, Any],
        records: dict[str, LastModified],
        status: dict[str, Any],
    ) -> NodePayload:
        """A payload from a message's checked parts (``FieldHolder.read_lcm``) and status."""
        payload = cls.__new__(cls)
        payload._definition = None
        payload._definition_class = definition_class
        payload._values, payload._records = values, records
        payload.status = status
        return payload

    @property
    def definition(self) -> NodeDefinition:
        """The definition with its field records (built once, on first use)."""
        if self._definition is None:
            self._definition = self.new_definition()
        return self._definition

    def new_definition(self) -> NodeDefinition:
        """A definition of its own with the payload's fields and records, for a new node."""
        if self._definition is not None:
            return self._definition.copy()
        records = self._records
        fields: dict[str, Any] = {
            name: BidirectionalField(value, records[name]) for name, value in self._values.items()
        }
        return self._definition_class(decoded_fields=fields)

    def writes(self) -> Iterator[tuple[str, Any, LastModified]]:
        """JSON name, value and record of every definition field."""
        if self._definition is not None:
            for name, held in self._definition.fields.items():
                yield name, held.value, held.modified  # type: ignore[union-attr]
            return
        records = self._records
        for name, value in self._values.items():
            yield name, value, records[name]


@dataclass
class TreeSnapshot:
    """One publication on ``BEHAVIOR_TREE``.

    Attributes:
        sender_id: the publishing replica.
        sender_role: robot or operator.
        update_number: the sender's publication count; gaps are drops.
        utime: the sender's clock at publication [us].
        root_id: the root reference (0: no tree).
        root_modified: the root reference's record.
        execution: JSON name -> (value, record) of each execution control field.
        manual_step_requests: how many manual steps the sender has requested.
        failure_reset_requests: how many failure resets the sender has requested.
        stop_requests: how many execution stops the sender has requested.
        all_headers: whether ``headers`` has every node of the sender (sent every second and
            when a peer joins) or only the nodes whose header changed since the last tick.
        headers: the sender's nodes (all of them or the changed ones), depth first.
        payloads: node id -> full payload, for the nodes sent in full.
        tombstones: node id -> record of its deletion, for recently deleted nodes and for
            deleted nodes a peer still announced.
        robot_id: the robot the sender follows (a robot: itself; 0: none yet). Replicas
            ignore an operator that follows another robot than theirs.
    """

    sender_id: int
    sender_role: ReplicaRole
    update_number: int
    utime: int
    root_id: int
    root_modified: LastModified
    execution: dict[str, tuple[Any, LastModified]]
    manual_step_requests: int = 0
    failure_reset_requests: int = 0
    stop_requests: int = 0
    all_headers: bool = True
    headers: list[NodeHeader] = field(default_factory=list)
    payloads: dict[int, NodePayload] = field(default_factory=dict)
    tombstones: dict[int, LastModified] = field(default_factory=dict)
    robot_id: int = 0
