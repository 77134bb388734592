"""One replica's published tree as plain, validated objects: what the codec reads and writes."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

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


@dataclass(frozen=True)
class NodePayload:
    """The full typed payload of one node.

    Attributes:
        definition: the definition with its field records, detached from any tree.
        status: JSON name -> value of each robot-owned status field.
    """

    definition: NodeDefinition
    status: dict[str, Any]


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
