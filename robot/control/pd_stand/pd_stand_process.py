"""``bin/pd-stand``: the joint-PD stand on LCM, SIM_SENSORS in and JOINT_COMMAND out."""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

from lcmtypes import channels, sim_sensors_t
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from robot.control.pd_stand.pd_stand_controller import PdStandController
from robot.control.pd_stand.pd_stand_errors import PdStandError
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.process.heartbeat_publisher import HeartbeatPublisher

LOG = logging.getLogger(__name__)

PROCESS_NAME = "pd-stand"
# the sim's control tick (MJCF timestep 0.002 s); only the heartbeat's health compares with it
DEFAULT_EXPECTED_RATE_HZ = 500.0
# short enough that SIGTERM/SIGINT and --duration are noticed promptly
HANDLE_TIMEOUT_MS = 100
# the first bad messages are all logged, then one in this many, so a broken sender cannot flood
LOG_EVERY_BAD = 100


class PdStandProcess:
    """Owns the LCM handle of a PdStandController: answers each SIM_SENSORS with a JOINT_COMMAND.

    The command carries the sensors' utime, so the lockstep sim steps on it. An undecodable or
    unusable sensor message is counted, logged, reported in the heartbeat and dropped (the sim
    then times out on that tick and holds the previous command). The HEARTBEAT ("pd-stand") goes
    out at 2 Hz while sensor messages arrive.

    Args:
        lc: the LCM handle.
        description: the robot description; loaded from the default MJCF when None.
        expected_rate_hz: the sensor rate the heartbeat's health is judged against [Hz].
        monotonic: the wall clock of the heartbeat's rate and of ``run``'s duration [s].
        **controller_options: keyword arguments of ``PdStandController``.
    """

    def __init__(
        self,
        lc: Any,
        description: RobotDescription | None = None,
        expected_rate_hz: float = DEFAULT_EXPECTED_RATE_HZ,
        monotonic: Callable[[], float] = time.monotonic,
        **controller_options: Any,
    ) -> None:
        self.lc = lc
        self.controller = PdStandController(
            description or load_robot_description(), **controller_options
        )
        self.heartbeat = HeartbeatPublisher(lc, PROCESS_NAME, expected_rate_hz)
        self.published = 0
        self.bad_messages = 0
        self.stopped = False
        self._monotonic = monotonic
        lc.subscribe(channels.SIM_SENSORS, self._on_sensors)

    def _on_sensors(self, channel: str, data: bytes) -> None:
        try:
            command = self.controller.command(sim_sensors_t.decode(data))
        except (ValueError, PdStandError) as error:
            self.bad_messages += 1
            if self.bad_messages <= 10 or self.bad_messages % LOG_EVERY_BAD == 0:
                LOG.warning(
                    "dropped a %s message (%d so far): %s", channel, self.bad_messages, error
                )
            self.heartbeat.error(f"bad {channel} message: {error}")
            return
        self.lc.publish(channels.JOINT_COMMAND, command.encode())
        self.published += 1
        self.heartbeat.iteration(self._monotonic(), command.utime)

    def stop(self) -> None:
        """Ends ``run`` after the current message (safe from a signal handler)."""
        self.stopped = True

    def run(self, duration_s: float | None = None) -> None:
        """Answers sensor messages as they come until ``stop`` or the duration is over.

        Args:
            duration_s: stop after this much wall time [s]; None runs until ``stop``.
        """
        start_s = self._monotonic()
        while not self.stopped and (duration_s is None or self._monotonic() - start_s < duration_s):
            try:
                self.lc.handle_timeout(HANDLE_TIMEOUT_MS)
            except OSError:
                # a signal interrupts LCM's select; SIGTERM/SIGINT set ``stopped`` first
                if self.stopped:
                    return


def main(argv: list[str] | None = None) -> int:
    """Run bin/pd-stand."""
    parser = argparse.ArgumentParser(prog=PROCESS_NAME, description=__doc__.split(": ", 1)[1])
    parser.add_argument(
        "--no-gravity-compensation", action="store_true", help="plain PD, no feed-forward torque"
    )
    parser.add_argument(
        "--expected-rate",
        type=float,
        default=DEFAULT_EXPECTED_RATE_HZ,
        help="sensor rate the heartbeat health is judged against [Hz]",
    )
    parser.add_argument("--duration", type=float, help="stop after this many seconds")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format=f"{PROCESS_NAME}: %(message)s")
    try:
        lc = open_lcm()
    except LcmUnavailableError as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
        return 1
    process = PdStandProcess(
        lc,
        expected_rate_hz=args.expected_rate,
        gravity_compensation=not args.no_gravity_compensation,
    )
    signal.signal(signal.SIGTERM, lambda *_: process.stop())
    signal.signal(signal.SIGINT, lambda *_: process.stop())
    print(
        f"{PROCESS_NAME}: {channels.SIM_SENSORS} -> {channels.JOINT_COMMAND} on {lcm_url()}",
        flush=True,
    )
    process.run(args.duration)
    print(
        f"{PROCESS_NAME}: stopped after {process.published} commands, "
        f"{process.bad_messages} bad messages",
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
