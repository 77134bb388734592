"""``bin/kinematic-robot``: the kinematic robot on LCM instead of sim, estimator, controller."""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

from lcmtypes import channels
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from robot.kinematic.kinematic_robot import KinematicRobot
from robot.model.robot_description import RobotDescription, load_robot_description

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
    FOOTSTEP_STATUS events of the tick; the HEARTBEAT goes out at 2 Hz. Commands come through
    the guarded edge, which counts and drops what does not decode or check.

    Args:
        lc: the LCM handle, or the process's guarded edge.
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
        self.edge = GuardedEdge.of(lc)
        self.rate_hz = rate_hz
        self.robot = KinematicRobot(description or load_robot_description(), now_s=0.0)
        self.heartbeat = HeartbeatPublisher(self.edge, PROCESS_NAME, rate_hz)
        self.ticks = 0
        self.stopped = False
        self._monotonic = monotonic
        # a replayed command (older than the newest on its channel) is dropped, not obeyed
        for channel in COMMAND_CHANNELS:
            self.edge.subscribe(channel, self._on_command, in_order=True, same_utime_ok=True)

    @property
    def decode_errors(self) -> int:
        """Commands the guarded edge dropped before they reached the robot."""
        return self.edge.rejections.total

    def _on_command(self, channel: str, message: Any) -> None:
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
        while self.edge.handle_timeout(0) > 0:
            handled += 1
        return handled

    def tick(self) -> None:
        """Advances robot time by one period, steps the robot and publishes its outputs."""
        self.ticks += 1
        self.robot.step(self.ticks / self.rate_hz)
        self.edge.publish(channels.ROBOT_STATE, self.robot.state_message())
        self.edge.publish(channels.CONTROLLER_STATUS, self.robot.controller_status_message())
        self.edge.publish(channels.TASK_STATUS, self.robot.task_status_message())
        for event in self.robot.take_footstep_events():
            self.edge.publish(channels.FOOTSTEP_STATUS, event)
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
                    self.edge.handle_timeout(max(1, int(remaining_s * 1000)))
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
    url = lcm_url()
    try:
        lc = open_lcm(url)
    except LcmUnavailableError as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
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
    print(
        f"{PROCESS_NAME}: stopped after {process.ticks} ticks, {process.decode_errors} bad "
        f"messages ({process.edge.rejections.summary() or 'none'})",
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
