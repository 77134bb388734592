"""The one place a process turns LCM bytes into messages: decode, check, count, drop."""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

import lcmtypes
from lcmtypes import channels
from lcmtypes.message_checks import check_message
from lcmtypes.rejection_counts import RejectionCounts
from lcmtypes.utime_order import UtimeOrder

LOG = logging.getLogger(__name__)

Handler = Callable[[str, Any], None]
Decoder = Callable[[bytes], Any]
Check = Callable[[Any], None]

DEFAULT_MAX_BYTES = 1 << 20
"""Largest message accepted on a channel not listed in ``MAX_BYTES`` [bytes]."""
MAX_BYTES: dict[str, int] = {
    channels.CAMERA_COLOR: 16 << 20,
    channels.CAMERA_DEPTH: 16 << 20,
    channels.POINT_CLOUD: 16 << 20,
    channels.BEHAVIOR_TREE: 4 << 20,
    channels.BEHAVIOR_SCENE: 4 << 20,
    channels.signed(channels.BEHAVIOR_TREE): 4 << 20,
    channels.signed(channels.BEHAVIOR_SCENE): 4 << 20,
}
"""Per-channel size limits: images, clouds and full tree snapshots are large [bytes]."""
# the first drops of each channel and reason are all logged, then one in this many
LOG_EVERY = 100


class GuardedEdge:
    """Wraps a process's LCM handle so that no handler ever sees bytes.

    ``subscribe(channel, handler)`` decodes every message strictly as the channel's type
    (``channels.CHANNEL_TYPES``), refuses oversized ones, runs the checks (by default
    ``check_message``: finite floats, non-negative lengths and utime) and calls
    ``handler(channel, message)``. Whatever fails, the handler's own ``ValueError`` and any
    other exception it raises included, is counted in ``rejections`` by channel and reason,
    logged (the first ten of each, then one in a hundred) and dropped; the process goes on.

    Adopting it in a process: build one ``GuardedEdge(lc)`` at the start, subscribe through it,
    publish through it, hand it to ``HeartbeatPublisher`` (which reports the counts).

    Args:
        lc: the LCM handle (``lcm.LCM`` or a look-alike with subscribe/publish/handle_timeout).
        rejections: counts to add to, shared with another edge of the same process (the
            behavior process has one per network); by default its own.
        label: put before channel names in the counts, e.g. ``link/`` for the operator link.
    """

    def __init__(self, lc: Any, rejections: RejectionCounts | None = None, label: str = "") -> None:
        self.lc = lc
        self.rejections = rejections if rejections is not None else RejectionCounts()
        self.label = label
        self.accepted = 0
        self.publish_hooks: list[Callable[[str, bytes], None]] = []
        """Called with every message this edge publishes (the operator bridge forwards the
        behavior process's own messages this way, without a trip over the network)."""

    @property
    def last_rejection(self) -> str:
        """The newest drop, in words (``dropped CHANNEL (reason): detail``)."""
        return self.rejections.last

    @classmethod
    def of(cls, lc_or_edge: Any) -> GuardedEdge:
        """The edge itself, or a new edge around a bare LCM handle."""
        return lc_or_edge if isinstance(lc_or_edge, GuardedEdge) else cls(lc_or_edge)

    def subscribe(
        self,
        channel: str,
        handler: Handler,
        *,
        message_type: type[Any] | None = None,
        decode: Decoder | None = None,
        check: Check | None = None,
        max_bytes: int | None = None,
        in_order: bool = False,
        same_utime_ok: bool = False,
        max_step_s: float | None = None,
    ) -> Any:
        """Subscribe ``handler(channel, message)`` to ``channel``; returns LCM's subscription.

        Args:
            channel: the channel name (``lcmtypes.channels``).
            handler: takes the channel and the decoded, checked message.
            message_type: the lcmtypes class; by default the channel's in CHANNEL_TYPES.
            decode: a decoder of its own (bytes -> object) instead of ``message_type``'s; its
                errors count under their ``reason`` attribute when they have one. It does its
                own checking: ``check_message`` runs only on lcmtypes messages.
            check: a further check, after ``check_message``; raises ``ValueError``
                (``MessageRefused`` to name a reason) for an unusable message.
            max_bytes: the size limit; by default ``MAX_BYTES`` or ``DEFAULT_MAX_BYTES``.
            in_order: refuse messages whose ``utime`` is not newer than the newest passed
                (replays), following a sender's restart (``UtimeOrder``).
            same_utime_ok: with ``in_order``, pass a utime equal to the newest too.
            max_step_s: with ``in_order``, refuse a utime further than this ahead of the newest
                (``UtimeOrder.max_step_us``) [s].
        """
        if decode is None:
            if message_type is None:
                type_name = channels.CHANNEL_TYPES.get(channel)
                if type_name is None:
                    known = ", ".join(sorted(channels.CHANNEL_TYPES))
                    raise ValueError(
                        f"no message type for channel {channel!r}: pass message_type or decode "
                        f"(channels with a type: {known})"
                    )
                message_type = getattr(lcmtypes, type_name)
            decode = _strict_decoder(message_type)
            checks = [check_message] if check is None else [check_message, check]
        else:
            checks = [] if check is None else [check]
        limit = max_bytes or MAX_BYTES.get(channel, DEFAULT_MAX_BYTES)
        max_step_us = None if max_step_s is None else round(max_step_s * 1e6)
        order = (
            UtimeOrder(allow_same=same_utime_ok, max_step_us=max_step_us) if in_order else None
        )

        def receive(received_channel: str, data: bytes) -> None:
            if len(data) > limit:
                self.reject(received_channel, "too-large", f"{len(data)} bytes > {limit}")
                return
            try:
                message = decode(data)
                for each in checks:
                    each(message)
                if order is not None:
                    order.check(message)
            except Exception as error:  # noqa: BLE001 - every decode failure is counted here
                self.reject(received_channel, _reason(error, "malformed"), str(error))
                return
            self.accepted += 1
            try:
                handler(received_channel, message)
            except Exception as error:  # noqa: BLE001 - a bad message must not end the process
                reason = _reason(error, "") or "handler-error"
                self.reject(received_channel, reason, f"{type(error).__name__}: {error}")
                if (
                    reason == "handler-error"
                    and self.rejections.of(self.label + channel, reason) <= 3
                ):
                    LOG.warning("the %s handler raised", received_channel, exc_info=True)

        return self.lc.subscribe(channel, receive)

    def reject(self, channel: str, reason: str, detail: str) -> None:
        """Count and log one dropped message (also for drops decided after decoding)."""
        count = self.rejections.add(self.label + channel, reason, detail)
        if count <= 10 or count % LOG_EVERY == 0:
            LOG.warning("%s [%d so far]", self.rejections.last, count)

    def unsubscribe(self, subscription: Any) -> None:
        """Undo a ``subscribe``."""
        self.lc.unsubscribe(subscription)

    def publish(self, channel: str, message: Any) -> None:
        """Publish a message (encoded here) or bytes already encoded."""
        data = message if isinstance(message, (bytes, bytearray)) else message.encode()
        self.lc.publish(channel, data)
        for hook in self.publish_hooks:
            hook(channel, bytes(data))

    def handle_timeout(self, timeout_ms: int) -> int:
        """LCM's ``handle_timeout``: handle one message or wait up to ``timeout_ms``."""
        return int(self.lc.handle_timeout(timeout_ms))

    def fileno(self) -> int:
        """The handle's file descriptor, for ``select``."""
        return int(self.lc.fileno())


def _strict_decoder(message_type: type[Any]) -> Decoder:
    def decode(data: bytes) -> Any:
        return lcmtypes.decode(message_type, data)

    return decode


def _reason(error: Exception, default: str) -> str:
    reason = getattr(error, "reason", None)
    if isinstance(reason, str) and reason:
        return reason
    if isinstance(error, ValueError) and not default:
        return "refused"
    return default
