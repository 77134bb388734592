"""The 2 Hz HEARTBEAT every process publishes: name, pid, rate achieved, health, last error."""

from __future__ import annotations

import os
import socket
from typing import Any

from lcmtypes import channels, heartbeat_t

PERIOD_S = 0.5


class HeartbeatPublisher:
    """Counts a process's loop iterations and publishes its heartbeat every half second.

    Args:
        lc: the LCM handle.
        process_name: e.g. ``behavior``.
        expected_rate_hz: the main loop's nominal rate.
    """

    def __init__(self, lc: Any, process_name: str, expected_rate_hz: float) -> None:
        self.lc = lc
        self.process_name = process_name
        self.expected_rate_hz = expected_rate_hz
        self.last_error = ""
        self._iterations = 0
        self._period_start_s: float | None = None

    def error(self, message: str) -> None:
        """Report an error in the next heartbeats."""
        self.last_error = message

    def iteration(self, local_now_s: float, utime: int) -> None:
        """Count one loop iteration; publish when the period is over."""
        self._iterations += 1
        if self._period_start_s is None:
            self._period_start_s = local_now_s
            return
        elapsed_s = local_now_s - self._period_start_s
        if elapsed_s < PERIOD_S:
            return
        message = heartbeat_t()
        message.utime = utime
        message.process_name = self.process_name
        message.hostname = socket.gethostname()
        message.pid = os.getpid()
        message.rate_hz = self._iterations / elapsed_s
        message.expected_rate_hz = self.expected_rate_hz
        slow = message.rate_hz < 0.8 * self.expected_rate_hz
        message.health = (
            heartbeat_t.HEALTH_DEGRADED if slow or self.last_error else heartbeat_t.HEALTH_OK
        )
        message.last_error = self.last_error
        self.lc.publish(channels.HEARTBEAT, message.encode())
        self._iterations = 0
        self._period_start_s = local_now_s
