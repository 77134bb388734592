"""The app's one LCM edge besides the replica's: decode, check, count, keep latest; publish."""

from __future__ import annotations

import importlib
import logging
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from lcmtypes import channels

LOG = logging.getLogger(__name__)
HISTORY_S = 30.0
"""How far back the rolling histories reach (the plots' window) [s]."""
HISTORY_CHANNELS = (channels.CONTROLLER_STATUS,)
"""Channels whose messages are kept over the history window, for the plots."""
CONTROLLER_MODES = {0: "WALKING", 1: "DAMPING", 2: "STOP"}
HISTORY_STEP_S = 0.05
"""Spacing of kept history samples: a 500 Hz status is plotted at 20 Hz [s]."""


@dataclass
class ChannelRecord:
    """What arrived on one channel.

    Attributes:
        latest: the newest decoded message, or None.
        received_s: local time it arrived [s].
        count: messages received (high-rate ones are decoded only when shown).
        rejected: messages that failed to decode (dropped).
        last_error: why the latest rejected one failed.
    """

    latest: Any = None
    received_s: float = 0.0
    count: int = 0
    rejected: int = 0
    last_error: str = ""


@dataclass
class MessageInbox:
    """Subscribes to the channels the panels show; a handler never sees bytes.

    Attributes:
        events: (local time [s], source, text) of controller mode changes and refusals.

    Every message goes through ``_receive`` and is counted; high-rate channels keep only the
    newest bytes and decode them when a panel asks (``latest``), with the channel's generated
    type from ``channels.CHANNEL_TYPES``; heartbeats (per process) and the history samples are
    decoded on arrival. A message that fails to decode is counted and dropped.

    Args:
        lc: the LCM handle (the replica link's).
        monotonic: the local clock [s].
        names: the channels to follow.
    """

    lc: Any
    monotonic: Callable[[], float]
    names: tuple[str, ...] = (
        channels.HEARTBEAT,
        channels.CONTROLLER_STATUS,
        channels.CAMERA_COLOR,
        channels.DETECTIONS,
        channels.ROBOT_STATE,
    )
    records: dict[str, ChannelRecord] = field(default_factory=dict)
    heartbeats: dict[str, tuple[Any, float]] = field(default_factory=dict)
    history: dict[str, deque[tuple[float, Any]]] = field(default_factory=dict)
    events: deque[tuple[float, str, str]] = field(default_factory=lambda: deque(maxlen=500))

    def __post_init__(self) -> None:
        self._types = {name: _message_type(channels.CHANNEL_TYPES[name]) for name in self.names}
        self._subscriptions = [self.lc.subscribe(name, self._receive) for name in self.names]
        for name in self.names:
            self.records[name] = ChannelRecord()
        self._raw: dict[str, bytes] = {}

    def publish(self, channel: str, message: Any) -> None:
        """Send a message (teleoperation's footsteps): the app's only publication besides
        the replica's."""
        self.lc.publish(channel, message.encode())

    def close(self) -> None:
        """Stop receiving."""
        for subscription in self._subscriptions:
            self.lc.unsubscribe(subscription)
        self._subscriptions = []

    def latest(self, channel: str) -> Any:
        """The newest decoded message of a channel, or None (none yet, or it did not decode)."""
        record = self.records[channel]
        raw = self._raw.pop(channel, None)
        if raw is not None:
            decoded = self._decode(channel, raw)
            if decoded is not None:
                record.latest = decoded
        return record.latest

    def age_s(self, channel: str) -> float | None:
        """Seconds since the newest message of a channel arrived; None before the first."""
        record = self.records[channel]
        return None if record.count == 0 else self.monotonic() - record.received_s

    def _decode(self, channel: str, data: bytes) -> Any:
        try:
            return self._types[channel].decode(data)
        except (ValueError, IndexError, UnicodeDecodeError) as error:  # lcm's decode raises these
            record = self.records[channel]
            record.rejected += 1
            record.last_error = str(error) or type(error).__name__
            LOG.debug("dropped a %s message: %s", channel, record.last_error)
            return None

    def _receive(self, channel: str, data: bytes) -> None:
        record = self.records[channel]
        now_s = self.monotonic()
        record.received_s = now_s
        record.count += 1
        if channel == channels.HEARTBEAT:
            message = self._decode(channel, data)
            if message is not None:
                record.latest = message
                self.heartbeats[message.process_name] = (message, now_s)
            return
        self._raw[channel] = data
        if channel in HISTORY_CHANNELS:
            rolling = self.history.setdefault(channel, deque())
            if rolling and now_s - rolling[-1][0] < HISTORY_STEP_S:
                return
            message = self.latest(channel)
            if message is None:
                return
            if rolling:
                self._note_events(rolling[-1][1], message, now_s)
            rolling.append((now_s, message))
            while rolling and now_s - rolling[0][0] > HISTORY_S:
                rolling.popleft()

    def _note_events(self, before: Any, after: Any, now_s: float) -> None:
        """Controller mode changes (with the reason) and refused commands, for the logs."""
        if after.mode != before.mode:
            name = CONTROLLER_MODES.get(after.mode, str(after.mode))
            self.events.append((now_s, "controller", f"mode {name}: {after.mode_reason}"))
        if after.commands_rejected > before.commands_rejected:
            refused = after.commands_rejected - before.commands_rejected
            self.events.append(
                (now_s, "controller", f"refused {refused} command(s): {after.last_rejection}")
            )


def _message_type(type_name: str) -> Any:
    return getattr(importlib.import_module(f"lcmtypes.{type_name}"), type_name)
