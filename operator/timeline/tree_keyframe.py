"""A replica's whole tree as one robot snapshot, so a copy of the replica can be rebuilt."""

from __future__ import annotations

import zlib

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import NodeHeader, NodePayload, TreeSnapshot


def keyframe_bytes(replica: TreeReplica) -> bytes:
    """What an operator replica holds (every node in full, with its records, status version and
    location, and the execution fields) as the bytes of one robot publication, compressed
    (zlib level 1: about a tenth of the size, well under a millisecond either way)."""
    headers, payloads = [], {}
    for state in replica.tree or ():
        headers.append(
            NodeHeader(
                state.id,
                state.definition.type_byte(),
                replica.location_of(state.id),
                replica.hash_of(state.id),
                replica.status_version(state.id),
            )
        )
        payloads[state.id] = NodePayload(state.definition, state.values())
    snapshot = TreeSnapshot(
        sender_id=replica.robot_id or 0,
        sender_role=ReplicaRole.ROBOT,
        update_number=0,
        utime=0,
        root_id=replica.root_id if replica.tree is not None else 0,
        root_modified=replica.root_modified,
        execution={
            name: (value, replica.control.modified(name))
            for name, value in replica.control.values().items()
        },
        headers=headers,
        payloads=payloads,
    )
    return zlib.compress(codec.encode(snapshot), 1)


def restore(data: bytes, now_s: float) -> TreeReplica:
    """A fresh operator replica holding what ``keyframe_bytes`` captured."""
    replica = TreeReplica(ReplicaRole.OPERATOR)
    replica.receive(codec.decode(zlib.decompress(data)))
    replica.apply_received(now_s)
    return replica
