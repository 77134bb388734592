"""The app's one edge for LCM channels besides the replica's: decode, check, count, keep latest."""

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
HISTORY_STEP_S = 0.05
"""Spacing of kept history samples: a 500 Hz status is plotted at 20 Hz [s]."""


@dataclass
class ChannelRecord:
    """What arrived on one channel.

    Attributes:
        latest: the newest decoded message, or None.
        received_s: local time it arrived [s].
        count: messages decoded.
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

    Every message goes through ``_receive``: decoded with the channel's generated type (from
    ``channels.CHANNEL_TYPES``), counted, and kept as the newest of its channel; heartbeats are
    kept per process. A message that fails to decode is counted and dropped.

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

    def __post_init__(self) -> None:
        self._types = {name: _message_type(channels.CHANNEL_TYPES[name]) for name in self.names}
        self._subscriptions = [self.lc.subscribe(name, self._receive) for name in self.names]
        for name in self.names:
            self.records[name] = ChannelRecord()

    def close(self) -> None:
        """Stop receiving."""
        for subscription in self._subscriptions:
            self.lc.unsubscribe(subscription)
        self._subscriptions = []

    def latest(self, channel: str) -> Any:
        """The newest message of a channel, or None."""
        return self.records[channel].latest

    def age_s(self, channel: str) -> float | None:
        """Seconds since the newest message of a channel arrived; None before the first."""
        record = self.records[channel]
        return None if record.count == 0 else self.monotonic() - record.received_s

    def _receive(self, channel: str, data: bytes) -> None:
        record = self.records[channel]
        try:
            message = self._types[channel].decode(data)
        except (ValueError, IndexError, UnicodeDecodeError) as error:  # lcm's decode raises these
            record.rejected += 1
            record.last_error = str(error) or type(error).__name__
            LOG.debug("dropped a %s message: %s", channel, record.last_error)
            return
        now_s = self.monotonic()
        record.latest, record.received_s = message, now_s
        record.count += 1
        if channel == channels.HEARTBEAT:
            self.heartbeats[message.process_name] = (message, now_s)
        elif channel == channels.CONTROLLER_STATUS:
            rolling = self.history.setdefault(channel, deque())
            if rolling and now_s - rolling[-1][0] < HISTORY_STEP_S:
                return
            rolling.append((now_s, message))
            while rolling and now_s - rolling[0][0] > HISTORY_S:
                rolling.popleft()


def _message_type(type_name: str) -> Any:
    return getattr(importlib.import_module(f"lcmtypes.{type_name}"), type_name)
