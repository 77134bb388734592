"""``bin/pd-stand``: the joint-PD stand on LCM, SIM_SENSORS in and JOINT_COMMAND out."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from typing import Any

from lcmtypes import channels
from robot.control.pd_stand.pd_stand_controller import PdStandController
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.process.sensor_process import SensorProcess, serve

PROCESS_NAME = "pd-stand"
# the sim's control tick (MJCF timestep 0.002 s); only the heartbeat's health compares with it
DEFAULT_EXPECTED_RATE_HZ = 500.0


class PdStandProcess(SensorProcess):
    """Owns the LCM handle of a PdStandController: answers each SIM_SENSORS with a JOINT_COMMAND.

    The command carries the sensors' utime, so the lockstep sim steps on it; an unusable sensor
    message is dropped (the sim then times out on that tick and holds the previous command).
    The rest is ``SensorProcess``'s, heartbeat "pd-stand" included.

    Args:
        lc: the LCM handle.
        description: the robot description; loaded from the default MJCF when None.
        expected_rate_hz: the sensor rate the heartbeat's health is judged against [Hz].
        monotonic: the wall clock of the heartbeat's rate and of ``run``'s duration [s].
        **controller_options: keyword arguments of ``PdStandController``.
    """

    output_channel = channels.JOINT_COMMAND

    def __init__(
        self,
        lc: Any,
        description: RobotDescription | None = None,
        expected_rate_hz: float = DEFAULT_EXPECTED_RATE_HZ,
        monotonic: Callable[[], float] = time.monotonic,
        **controller_options: Any,
    ) -> None:
        self.controller = PdStandController(
            description or load_robot_description(), **controller_options
        )
        super().__init__(lc, PROCESS_NAME, expected_rate_hz, monotonic)

    def respond(self, sensors: Any) -> Any:
        """The joint command answering one sensor message."""
        return self.controller.command(sensors)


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
    return serve(
        PROCESS_NAME,
        lambda lc: PdStandProcess(
            lc,
            expected_rate_hz=args.expected_rate,
            gravity_compensation=not args.no_gravity_compensation,
        ),
        args.duration,
        "commands",
    )


if __name__ == "__main__":
    sys.exit(main())
