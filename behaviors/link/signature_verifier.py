"""Checking what operators send the robot: key, signature, freshness, sequence per sender."""

from __future__ import annotations

import hmac
from collections import OrderedDict
from typing import Any

from behaviors.link.message_signer import mac_of
from behaviors.link.operator_key import key_id
from lcmtypes.message_checks import MessageRefused

DEFAULT_MAX_AGE_S = 30.0
# senders remembered for replay checks; the least recently heard is forgotten first
MAX_SENDERS = 4096


class SignatureVerifier:
    """Passes a signed message only when the robot's key signed it, once, recently.

    Refusals (``MessageRefused.reason``): ``no-key`` (the robot has none), ``wrong-key`` (another
    key's id), ``bad-signature``, ``stale`` (its time further than ``max_age_s`` from the robot's
    wall clock: old captures, even after the robot restarts), ``replayed`` (a sequence number not
    above the newest accepted from that sender).

    Args:
        key: the operator link's shared key; None refuses everything.
        max_age_s: how far a message's time may be from the robot's wall clock [s].
    """

    def __init__(self, key: bytes | None, max_age_s: float = DEFAULT_MAX_AGE_S) -> None:
        self.key = key
        self.key_id = key_id(key) if key is not None else ""
        self.max_age_s = max_age_s
        self._newest: OrderedDict[int, int] = OrderedDict()

    def verify(self, channel: str, message: Any, wall_now_s: float) -> bytes:
        """The inner bytes of a ``signed_message_t`` for ``channel``; raises MessageRefused."""
        if self.key is None:
            raise MessageRefused("no-key", "the robot has no operator key: it accepts nothing")
        if message.key_id != self.key_id:
            raise MessageRefused(
                "wrong-key",
                f"signed with key {message.key_id!r}, the robot's is {self.key_id!r} "
                "(bin/operator-key import the robot's key)",
            )
        if not hmac.compare_digest(bytes(message.mac), mac_of(self.key, channel, message)):
            raise MessageRefused("bad-signature", f"sender {message.sender_id}: HMAC mismatch")
        age_s = wall_now_s - message.utime / 1e6
        if abs(age_s) > self.max_age_s:
            raise MessageRefused(
                "stale",
                f"sender {message.sender_id}: signed {age_s:.1f} s from the robot's clock "
                f"(limit {self.max_age_s:g} s; are both clocks set?)",
            )
        newest = self._newest.get(message.sender_id, 0)
        if message.sequence <= newest:
            raise MessageRefused(
                "replayed",
                f"sender {message.sender_id}: sequence {message.sequence}, newest {newest}",
            )
        self._newest[message.sender_id] = message.sequence
        self._newest.move_to_end(message.sender_id)
        if len(self._newest) > MAX_SENDERS:
            self._newest.popitem(last=False)
        return bytes(message.payload)
