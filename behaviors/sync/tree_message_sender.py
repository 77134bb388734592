"""Who sent a BEHAVIOR_TREE message, read from its first bytes without decoding the tree."""

from __future__ import annotations

import struct

from behaviors.fields.replica_role import ReplicaRole
from lcmtypes import behavior_tree_t

_FINGERPRINT = behavior_tree_t._get_packed_fingerprint()
_SENDER = struct.Struct(">qqb")  # behavior_tree_t's first fields: utime, sender id, sender role


def peek_sender(data: bytes) -> tuple[int, ReplicaRole] | None:
    """(sender id, role) of an encoded tree message; None if it is not one or the role is bad.

    Tools that only sort messages by sender (the recorder, the timeline's index) use this; a
    full ``tree_message_codec.decode`` still validates whatever is applied.
    """
    if len(data) < len(_FINGERPRINT) + _SENDER.size or data[: len(_FINGERPRINT)] != _FINGERPRINT:
        return None
    _, sender_id, role = _SENDER.unpack_from(data, len(_FINGERPRINT))
    try:
        return sender_id, ReplicaRole(role)
    except ValueError:
        return None
