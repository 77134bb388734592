"""The 2 Hz HEARTBEAT every process publishes: name, pid, rate, health, errors, drops."""

from __future__ import annotations

import os
import socket
from typing import Any

from lcmtypes import channels, heartbeat_t
from lcmtypes.guarded_edge import GuardedEdge

PERIOD_S = 0.5


class HeartbeatPublisher:
    """Counts a process's loop iterations and publishes its heartbeat every half second.

    It reports the process's guarded edge too: how many messages it dropped and the most
    frequent channel/reason pairs; a period with new drops is degraded health, with the newest
    drop as the last error.

    Args:
        edge: the process's guarded LCM edge (a bare LCM handle gets an edge of its own).
        process_name: e.g. ``behavior``.
        expected_rate_hz: the main loop's nominal rate.
    """

    def __init__(self, edge: GuardedEdge | Any, process_name: str, expected_rate_hz: float) -> None:
        self.edge = GuardedEdge.of(edge)
        self.process_name = process_name
        self.expected_rate_hz = expected_rate_hz
        self._error = ""
        self._drops_at_error = 0
        self._iterations = 0
        self._period_start_s: float | None = None

    def error(self, message: str) -> None:
        """Report an error in the next heartbeats."""
        self._error = message
        self._drops_at_error = self.edge.rejections.total

    @property
    def last_error(self) -> str:
        """The newest error: one reported here, or the edge's newest dropped message."""
        if self.edge.rejections.total > self._drops_at_error:
            return self.edge.last_rejection
        return self._error

    def iteration(self, local_now_s: float, utime: int) -> None:
        """Count one loop iteration; publish when the period is over.

        ``utime`` is the process's clock [us]. An operator's estimate of robot time can read a
        little below 0 just as the robot's clock starts; that is sent as 0, since receivers
        refuse a heartbeat from before time 0.
        """
        self._iterations += 1
        if self._period_start_s is None:
            self._period_start_s = local_now_s
            return
        elapsed_s = local_now_s - self._period_start_s
        if elapsed_s < PERIOD_S:
            return
        message = heartbeat_t()
        message.utime = max(0, utime)
        message.process_name = self.process_name
        message.hostname = socket.gethostname()
        message.pid = os.getpid()
        message.rate_hz = self._iterations / elapsed_s
        message.expected_rate_hz = self.expected_rate_hz
        slow = message.rate_hz < 0.8 * self.expected_rate_hz
        rejections = self.edge.rejections
        message.health = (
            heartbeat_t.HEALTH_DEGRADED if slow or self.last_error else heartbeat_t.HEALTH_OK
        )
        message.last_error = self.last_error
        message.messages_rejected = rejections.total
        message.rejections = rejections.summary()
        self.edge.publish(channels.HEARTBEAT, message)
        self._iterations = 0
        self._period_start_s = local_now_s
