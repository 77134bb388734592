"""The base of processes that answer every SIM_SENSORS message with one message of their own."""

from __future__ import annotations

import abc
import logging
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

from behaviors.errors import StackError
from lcmtypes import channels
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.message_checks import MessageRefused
from robot.process.heartbeat_publisher import HeartbeatPublisher

# short enough that SIGTERM/SIGINT and --duration are noticed promptly
HANDLE_TIMEOUT_MS = 100


def serve(
    process_name: str,
    build: Callable[[Any], SensorProcess],
    duration_s: float | None,
    replies: str,
) -> int:
    """The ``main`` of a sensor process: open LCM, build, run until a signal, report; exit code.

    Args:
        process_name: the program's name, for its messages.
        build: makes the process on the opened LCM handle.
        duration_s: stop after this many seconds; None runs until SIGTERM or SIGINT.
        replies: what its replies are called in the closing line, e.g. "states".
    """
    logging.basicConfig(level=logging.INFO, format=f"{process_name}: %(message)s")
    try:
        lc = open_lcm()
    except LcmUnavailableError as error:
        print(f"{process_name}: {error}", file=sys.stderr)
        return 1
    process = build(lc)
    signal.signal(signal.SIGTERM, lambda *_: process.stop())
    signal.signal(signal.SIGINT, lambda *_: process.stop())
    print(
        f"{process_name}: {channels.SIM_SENSORS} -> {process.output_channel} on {lcm_url()}",
        flush=True,
    )
    process.run(duration_s)
    print(
        f"{process_name}: stopped after {process.published} {replies}, "
        f"{process.bad_messages} bad messages ({process.edge.rejections.summary() or 'none'})",
        flush=True,
    )
    return 0


class SensorProcess(abc.ABC):
    """Owns an LCM handle: each SIM_SENSORS in gives one message out, on ``output_channel``.

    Messages come through the process's guarded edge: an undecodable or unusable sensor message
    is counted by reason, logged, reported in the heartbeat and dropped. The heartbeat goes out
    at 2 Hz while sensor messages arrive.

    Args:
        lc: the LCM handle, or the process's guarded edge.
        process_name: the heartbeat's name.
        expected_rate_hz: the sensor rate the heartbeat's health is judged against [Hz].
        monotonic: the wall clock of the heartbeat's rate and of ``run``'s duration [s].
    """

    output_channel: str = ""

    def __init__(
        self,
        lc: Any,
        process_name: str,
        expected_rate_hz: float,
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        self.edge = GuardedEdge.of(lc)
        self.heartbeat = HeartbeatPublisher(self.edge, process_name, expected_rate_hz)
        self.published = 0
        self.stopped = False
        self._monotonic = monotonic
        self.edge.subscribe(channels.SIM_SENSORS, self._on_sensors)

    @property
    def bad_messages(self) -> int:
        """Sensor messages dropped so far, for any reason."""
        return self.edge.rejections.of(channels.SIM_SENSORS)

    @abc.abstractmethod
    def respond(self, sensors: Any) -> Any:
        """The message answering one sensor message; raise ValueError or a StackError to drop it."""

    def _on_sensors(self, channel: str, sensors: Any) -> None:
        try:
            reply = self.respond(sensors)
        except StackError as error:
            raise MessageRefused("refused", str(error)) from error
        self.edge.publish(self.output_channel, reply)
        self.published += 1
        self.heartbeat.iteration(self._monotonic(), reply.utime)

    def handle_pending(self) -> int:
        """Handles every message already received, without waiting; returns how many."""
        handled = 0
        while self.edge.handle_timeout(0) > 0:
            handled += 1
        return handled

    def stop(self) -> None:
        """Ends ``run`` after the current message (safe from a signal handler)."""
        self.stopped = True

    def run(self, duration_s: float | None = None) -> None:
        """Handles sensor messages as they come until ``stop`` or the duration is over.

        Args:
            duration_s: stop after this much wall time [s]; None runs until ``stop``.
        """
        start_s = self._monotonic()
        while not self.stopped and (duration_s is None or self._monotonic() - start_s < duration_s):
            try:
                self.edge.handle_timeout(HANDLE_TIMEOUT_MS)
            except OSError:
                # a signal interrupts LCM's select; SIGTERM/SIGINT set ``stopped`` first
                if self.stopped:
                    return
