"""``bin/kinematic-robot``: the kinematic robot on LCM instead of sim, estimator, controller."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

import lcm

import lcmtypes
from lcmtypes import channels
from lcmtypes.channels import DEFAULT_LCM_URL
from robot.kinematic.kinematic_robot import KinematicRobot
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.process.heartbeat_publisher import HeartbeatPublisher

LOG = logging.getLogger(__name__)

PROCESS_NAME = "kinematic-robot"
DEFAULT_RATE_HZ = 250.0
COMMAND_CHANNELS = (
    channels.CONTROLLER_FOOTSTEPS,
    channels.CONTROLLER_ARM_TRAJECTORY,
    channels.CONTROLLER_HAND_POSE_TRAJECTORY,
    channels.CONTROLLER_CHEST_TRAJECTORY,
    channels.CONTROLLER_PELVIS_TRAJECTORY,
    channels.CONTROLLER_NECK_TRAJECTORY,
    channels.CONTROLLER_FOOT_TRAJECTORY,
    channels.CONTROLLER_HAND_COMMAND,
    channels.CONTROLLER_GRIPPER_COMMAND,
    channels.CONTROLLER_WHOLE_BODY_TRAJECTORY,
    channels.CONTROLLER_MODE,
)
# a loop further behind the wall clock than this restarts its pacing instead of bursting ticks
MAX_LAG_S = 0.1


class KinematicRobotProcess:
    """Owns the LCM handle of a KinematicRobot: decodes commands, ticks, publishes.

    Every tick advances robot time by one period (robot time starts at 0) and publishes
    ROBOT_STATE, CONTROLLER_STATUS, TASK_STATUS (every tick, as task_status_t documents) and the
    FOOTSTEP_STATUS events of the tick; the HEARTBEAT goes out at 2 Hz.

    Args:
        lc: the LCM handle.
        description: the robot description; loaded from the default MJCF when None.
        rate_hz: ticks per second of robot time, paced to the wall clock by ``run``.
        monotonic: the wall clock used for pacing and the heartbeat [s].
    """

    def __init__(
        self,
        lc: Any,
        description: RobotDescription | None = None,
        rate_hz: float = DEFAULT_RATE_HZ,
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        if not rate_hz > 0.0:
            raise ValueError(f"rate must be positive, got {rate_hz} Hz")
        self.lc = lc
        self.rate_hz = rate_hz
        self.robot = KinematicRobot(description or load_robot_description(), now_s=0.0)
        self.heartbeat = HeartbeatPublisher(lc, PROCESS_NAME, rate_hz)
        self.ticks = 0
        self.decode_errors = 0
        self.stopped = False
        self._monotonic = monotonic
        for channel in COMMAND_CHANNELS:
            lc.subscribe(channel, self._on_command)

    def _on_command(self, channel: str, data: bytes) -> None:
        message_type = getattr(lcmtypes, channels.CHANNEL_TYPES[channel])
        try:
            message = message_type.decode(data)
        except ValueError as error:
            self.decode_errors += 1
            LOG.warning("dropped a %s message (%d so far): %s", channel, self.decode_errors, error)
            self.heartbeat.error(f"undecodable {channel} message: {error}")
            return
        outcome = self.robot.command(channel, message)
        if not outcome.accepted:
            LOG.warning(
                "refused %s command %d (%d refused so far): %s",
                channel,
                getattr(message, "command_id", 0),
                self.robot.rejected_count,
                outcome.reason,
            )

    def handle_pending(self) -> int:
        """Handles every message already received, without waiting; returns how many."""
        handled = 0
        while self.lc.handle_timeout(0) > 0:
            handled += 1
        return handled

    def tick(self) -> None:
        """Advances robot time by one period, steps the robot and publishes its outputs."""
        self.ticks += 1
        self.robot.step(self.ticks / self.rate_hz)
        self.lc.publish(channels.ROBOT_STATE, self.robot.state_message().encode())
        self.lc.publish(channels.CONTROLLER_STATUS, self.robot.controller_status_message().encode())
        self.lc.publish(channels.TASK_STATUS, self.robot.task_status_message().encode())
        for event in self.robot.take_footstep_events():
            self.lc.publish(channels.FOOTSTEP_STATUS, event.encode())
        self.heartbeat.iteration(self._monotonic(), int(round(self.robot.now_s * 1e6)))

    def stop(self) -> None:
        """Ends ``run`` after the current tick (safe from a signal handler)."""
        self.stopped = True

    def run(self, duration_s: float | None = None) -> None:
        """Ticks at ``rate_hz`` paced to the wall clock, handling commands between ticks.

        Args:
            duration_s: stop after this much wall time [s]; None runs until ``stop``.
        """
        period_s = 1.0 / self.rate_hz
        start_s = self._monotonic()
        deadline_s = start_s + period_s
        while not self.stopped and (duration_s is None or self._monotonic() - start_s < duration_s):
            remaining_s = deadline_s - self._monotonic()
            while remaining_s > 0.0 and not self.stopped:
                try:
                    self.lc.handle_timeout(max(1, int(remaining_s * 1000)))
                except OSError:
                    # a signal interrupts LCM's select; SIGTERM/SIGINT set ``stopped`` first
                    if self.stopped:
                        return
                remaining_s = deadline_s - self._monotonic()
            self.handle_pending()
            self.tick()
            deadline_s += period_s
            if self._monotonic() - deadline_s > MAX_LAG_S:
                deadline_s = self._monotonic() + period_s


def main(argv: list[str] | None = None) -> int:
    """Run bin/kinematic-robot."""
    parser = argparse.ArgumentParser(prog=PROCESS_NAME, description=__doc__.split(": ", 1)[1])
    parser.add_argument("--rate", type=float, default=DEFAULT_RATE_HZ, help="tick rate [Hz]")
    parser.add_argument("--duration", type=float, help="stop after this many seconds")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format=f"{PROCESS_NAME}: %(message)s")
    url = os.environ.get("LCM_DEFAULT_URL", DEFAULT_LCM_URL)
    try:
        lc = lcm.LCM(url)
    except RuntimeError as error:
        print(
            f"{PROCESS_NAME}: cannot open LCM at {url}: {error} (multicast needs a route: "
            "ip route add 239.0.0.0/8 dev lo)",
            file=sys.stderr,
        )
        return 1
    process = KinematicRobotProcess(lc, rate_hz=args.rate)
    signal.signal(signal.SIGTERM, lambda *_: process.stop())
    signal.signal(signal.SIGINT, lambda *_: process.stop())
    print(
        f"{PROCESS_NAME}: KINEMATIC robot (no dynamics; controller status says "
        f"qp_solver='kinematic') at {args.rate:g} Hz on {url}",
        flush=True,
    )
    process.run(args.duration)
    print(f"{PROCESS_NAME}: stopped after {process.ticks} ticks", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
