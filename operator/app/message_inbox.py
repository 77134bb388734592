"""The panels' messages besides the replica's, behind the link's guarded edge: keep latest."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge

HISTORY_S = 30.0
"""How far back the rolling histories reach (the plots' window) [s]."""
HISTORY_CHANNELS = (channels.CONTROLLER_STATUS,)
"""Channels whose messages are kept over the history window, for the plots."""
CONTROLLER_MODES = {0: "WALKING", 1: "DAMPING", 2: "STOP"}
HISTORY_STEP_S = 0.05
"""Spacing of kept history samples: a 500 Hz status is plotted at 20 Hz [s]."""
REPLACED_AFTER_S = 5.0
"""A process silent this long gives its row up to a newer one of its name and host (a restart)."""

ProcessKey = tuple[str, str, int]
"""(process name, host name, pid): one running process."""


@dataclass
class ChannelRecord:
    """What arrived on one channel.

    Attributes:
        latest: the newest message, or None.
        received_s: local time it arrived [s].
        count: messages received (those the edge passed).
    """

    latest: Any = None
    received_s: float = 0.0
    count: int = 0


@dataclass
class MessageInbox:
    """Subscribes to the channels the panels show; a handler never sees bytes.

    Attributes:
        events: (local time [s], source, text) of controller mode changes and refusals.

    Every message comes through the guarded edge (``GuardedEdge``): decoded strictly as the
    channel's type and checked there, a bad one counted in the edge's ``rejections`` and dropped
    before any handler sees it. Heartbeats are kept per process (name, host and pid: two operator
    apps are two rows; a restarted process replaces its silent old row), controller status also
    over the history window, for the plots.

    Args:
        edge: the guarded edge of the replica's link (the operator link): one edge, one count
            of rejections per process.
        monotonic: the local clock [s].
        names: the channels to follow.
    """

    edge: GuardedEdge
    monotonic: Callable[[], float]
    names: tuple[str, ...] = (
        channels.HEARTBEAT,
        channels.CONTROLLER_STATUS,
        channels.CAMERA_COLOR,
        channels.DETECTIONS,
        channels.ROBOT_STATE,
        channels.POINT_CLOUD,
    )
    records: dict[str, ChannelRecord] = field(default_factory=dict)
    heartbeats: dict[ProcessKey, tuple[Any, float]] = field(default_factory=dict)
    history: dict[str, deque[tuple[float, Any]]] = field(default_factory=dict)
    events: deque[tuple[float, str, str]] = field(default_factory=lambda: deque(maxlen=500))

    def __post_init__(self) -> None:
        self._subscriptions = [self.edge.subscribe(name, self._receive) for name in self.names]
        for name in self.names:
            self.records[name] = ChannelRecord()

    def close(self) -> None:
        """Stop receiving."""
        for subscription in self._subscriptions:
            self.edge.unsubscribe(subscription)
        self._subscriptions = []

    def latest(self, channel: str) -> Any:
        """The newest message of a channel, or None before the first."""
        return self.records[channel].latest

    def age_s(self, channel: str) -> float | None:
        """Seconds since the newest message of a channel arrived; None before the first."""
        record = self.records[channel]
        return None if record.count == 0 else self.monotonic() - record.received_s

    def heartbeat(self, name: str) -> Any:
        """The newest heartbeat of a process name (any host, any pid), or None."""
        beats = [entry for key, entry in self.heartbeats.items() if key[0] == name]
        return max(beats, key=lambda entry: entry[1])[0] if beats else None

    def _heartbeat(self, message: Any, now_s: float) -> None:
        key = (message.process_name, message.hostname, message.pid)
        for other in [k for k in self.heartbeats if k[:2] == key[:2] and k != key]:
            if now_s - self.heartbeats[other][1] > REPLACED_AFTER_S:
                del self.heartbeats[other]
        self.heartbeats[key] = (message, now_s)

    def _receive(self, channel: str, message: Any) -> None:
        record = self.records[channel]
        now_s = self.monotonic()
        record.received_s = now_s
        record.count += 1
        record.latest = message
        if channel == channels.HEARTBEAT:
            self._heartbeat(message, now_s)
        if channel in HISTORY_CHANNELS:
            rolling = self.history.setdefault(channel, deque())
            if rolling and now_s - rolling[-1][0] < HISTORY_STEP_S:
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
