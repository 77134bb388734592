"""Signing what an operator sends the robot: HMAC-SHA256, sender id, sequence number, time."""

from __future__ import annotations

import hashlib
import hmac
import struct
import time
from collections.abc import Callable
from typing import Any

from behaviors.link.operator_key import key_id
from lcmtypes import channels, signed_message_t

_DOMAIN = b"humanoid-operator-link-v1\0"


def mac_of(key: bytes, channel: str, message: Any) -> bytes:
    """The HMAC-SHA256 of a signed message over its inner channel and every field but the mac."""
    header = struct.pack(">qqq", message.utime, message.sender_id, message.sequence)
    body = b"".join(
        (_DOMAIN, channel.encode(), b"\0", header, message.key_id.encode(), b"\0", message.payload)
    )
    return hmac.new(key, body, hashlib.sha256).digest()


class MessageSigner:
    """Wraps messages for the operator link: one sender, one strictly increasing sequence.

    Args:
        key: the operator link's shared key.
        sender_id: this operator's id (its replica id).
        wall_clock: seconds since the epoch; the robot refuses messages too far from its own.
    """

    def __init__(
        self, key: bytes, sender_id: int, wall_clock: Callable[[], float] = time.time
    ) -> None:
        self.key = key
        self.key_id = key_id(key)
        self.sender_id = sender_id
        self.sequence = 0
        self._wall_clock = wall_clock

    def sign(self, channel: str, payload: bytes) -> signed_message_t:
        """The signed envelope of ``payload``, meant for ``channel`` on the robot."""
        self.sequence += 1
        message = signed_message_t()
        message.utime = int(self._wall_clock() * 1e6)
        message.sender_id = self.sender_id
        message.sequence = self.sequence
        message.key_id = self.key_id
        message.num_bytes = len(payload)
        message.payload = bytes(payload)
        message.mac = mac_of(self.key, channel, message)
        return message

    def publish(self, lc: Any, channel: str, message: Any) -> None:
        """Publish ``message`` (or its bytes), signed, on the operator link's SIGNED_ channel."""
        payload = bytes(message) if isinstance(message, (bytes, bytearray)) else message.encode()
        lc.publish(channels.signed(channel), self.sign(channel, payload).encode())
