"""Rate and size limits per operator, so one flooding sender cannot starve the robot."""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

from lcmtypes.message_checks import MessageRefused

# senders with a bucket; the least recently heard is forgotten first
MAX_SENDERS = 4096


@dataclass
class _Bucket:
    messages: float
    bytes: float
    at_s: float


class SenderLimits:
    """Token buckets per sender: messages per second and bytes per second, with bursts.

    The defaults carry an operator's normal traffic (tree and scene at 30 Hz, pings at 5 Hz,
    commands) several times over.

    Args:
        messages_per_s: sustained message rate per sender [1/s].
        bytes_per_s: sustained byte rate per sender [B/s].
        burst_s: how many seconds of either may come at once [s].
        max_message_bytes: the largest single message [B].
    """

    def __init__(
        self,
        messages_per_s: float = 300.0,
        bytes_per_s: float = 4e6,
        burst_s: float = 2.0,
        max_message_bytes: int = 4 << 20,
    ) -> None:
        self.messages_per_s = messages_per_s
        self.bytes_per_s = bytes_per_s
        self.burst_s = burst_s
        self.max_message_bytes = max_message_bytes
        self._buckets: OrderedDict[int, _Bucket] = OrderedDict()

    def admit(self, sender_id: int, size: int, now_s: float) -> None:
        """Take one message of ``size`` bytes from the sender's budget, or raise MessageRefused."""
        if size > self.max_message_bytes:
            raise MessageRefused(
                "too-large", f"sender {sender_id}: {size} bytes > {self.max_message_bytes}"
            )
        bucket = self._buckets.get(sender_id)
        full_messages = self.messages_per_s * self.burst_s
        full_bytes = self.bytes_per_s * self.burst_s
        if bucket is None:
            bucket = self._buckets[sender_id] = _Bucket(full_messages, full_bytes, now_s)
            if len(self._buckets) > MAX_SENDERS:
                self._buckets.popitem(last=False)
        self._buckets.move_to_end(sender_id)
        elapsed_s = max(0.0, now_s - bucket.at_s)
        bucket.messages = min(full_messages, bucket.messages + elapsed_s * self.messages_per_s)
        bucket.bytes = min(full_bytes, bucket.bytes + elapsed_s * self.bytes_per_s)
        bucket.at_s = now_s
        if bucket.messages < 1.0 or bucket.bytes < size:
            raise MessageRefused(
                "rate-limited",
                f"sender {sender_id}: over {self.messages_per_s:g} messages or "
                f"{self.bytes_per_s:g} bytes per second",
            )
        bucket.messages -= 1.0
        bucket.bytes -= size
