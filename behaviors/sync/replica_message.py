"""Decoding a replica's message and checking who sent it: shared by the tree and the scene."""

from __future__ import annotations

from typing import Any

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync.sync_message_error import SyncMessageError


def decode_replica_message(message_type: Any, data: bytes) -> Any:
    """Decode ``data`` as ``message_type``; check the sender's role and id.

    Raises:
        SyncMessageError: ``decode`` for bytes of another type, truncated or garbled;
            ``bad-role`` and ``bad-sender`` for an impossible sender.
    """
    try:
        message = message_type.decode(data)
    except Exception as error:  # the generated decoder raises ValueError, struct.error, ...
        raise SyncMessageError(
            "decode", f"not a {message_type.__name__} ({type(error).__name__}: {error})"
        ) from None
    if message.sender_role not in (ReplicaRole.ROBOT, ReplicaRole.OPERATOR):
        raise SyncMessageError("bad-role", f"sender role {message.sender_role}")
    if message.sender_id <= 0:
        raise SyncMessageError("bad-sender", f"sender id {message.sender_id}")
    return message
