"""``bin/estimator``: the state estimator on LCM, SIM_SENSORS in and ROBOT_STATE out."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from typing import Any

from lcmtypes import channels
from robot.estimation.state_estimator import StateEstimator
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.process.sensor_process import SensorProcess, serve

PROCESS_NAME = "estimator"
# the sim's control tick (MJCF timestep 0.002 s); only the heartbeat's health compares with it
DEFAULT_EXPECTED_RATE_HZ = 500.0


class EstimatorProcess(SensorProcess):
    """Owns the LCM handle of a StateEstimator: decodes SIM_SENSORS, publishes ROBOT_STATE.

    Every usable sensor message gives one ROBOT_STATE with the same utime; the rest is
    ``SensorProcess``'s: bad messages counted and dropped, the heartbeat ("estimator").

    Args:
        lc: the LCM handle.
        description: the robot description; loaded from the default MJCF when None.
        expected_rate_hz: the sensor rate the heartbeat's health is judged against [Hz].
        monotonic: the wall clock of the heartbeat's rate and of ``run``'s duration [s].
        **estimator_options: keyword arguments of ``StateEstimator``.
    """

    output_channel = channels.ROBOT_STATE

    def __init__(
        self,
        lc: Any,
        description: RobotDescription | None = None,
        expected_rate_hz: float = DEFAULT_EXPECTED_RATE_HZ,
        monotonic: Callable[[], float] = time.monotonic,
        **estimator_options: Any,
    ) -> None:
        self.estimator = StateEstimator(
            description or load_robot_description(), **estimator_options
        )
        super().__init__(lc, PROCESS_NAME, expected_rate_hz, monotonic)

    def respond(self, sensors: Any) -> Any:
        """The state estimate of one sensor message."""
        return self.estimator.update(sensors)


def main(argv: list[str] | None = None) -> int:
    """Run bin/estimator."""
    parser = argparse.ArgumentParser(prog=PROCESS_NAME, description=__doc__.split(": ", 1)[1])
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
        lambda lc: EstimatorProcess(lc, expected_rate_hz=args.expected_rate),
        args.duration,
        "states",
    )


if __name__ == "__main__":
    sys.exit(main())
