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
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from lcmtypes.message_checks import MessageRefused
from robot.process.edge_loop import EdgeLoop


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


class SensorProcess(EdgeLoop, abc.ABC):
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
