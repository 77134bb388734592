"""``bin/controller``: the whole-body controller on LCM, state and commands in, torques out."""

from __future__ import annotations

import argparse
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
from robot.control.wholebody.controller_session import COMMAND_CHANNELS, ControllerSession
from robot.control.wholebody.qp_solvers import SOLVERS
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.process.edge_loop import EdgeLoop

LOG = logging.getLogger(__name__)

PROCESS_NAME = "controller"
DEFAULT_EXPECTED_RATE_HZ = 500.0
# no ROBOT_STATE for this long (wall time) after the first: the drives get damping [s]
DEFAULT_STATE_TIMEOUT_S = 0.5


class ControllerProcess(EdgeLoop):
    """Owns the LCM handle of a ControllerSession.

    Each ROBOT_STATE is answered by one JOINT_COMMAND with its utime (the lockstep sim steps on
    it), sent before anything else is built, then a CONTROLLER_STATUS and the FOOTSTEP_STATUS
    events of the tick; TASK_STATUS goes out at 50 Hz and on footstep events.
    Commands are decoded and handed to the session; a refusal is logged. When ROBOT_STATE goes
    silent for ``state_timeout_s``, the controller enters DAMPING and sends a damping command
    for the next tick. Messages come through the guarded edge: undecodable or unusable ones,
    and robot states older than the newest (replays), are counted by reason and dropped.

    Args:
        lc: the LCM handle, or the process's guarded edge.
        description: the robot description; loaded from the default MJCF when None.
        solver: ``quadprog`` or ``osqp``.
        state_timeout_s: wall time without ROBOT_STATE before damping [s].
        monotonic: the wall clock [s].
    """

    handle_timeout_ms = 20

    def __init__(
        self,
        lc: Any,
        description: RobotDescription | None = None,
        *,
        solver: str = "quadprog",
        state_timeout_s: float = DEFAULT_STATE_TIMEOUT_S,
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        self.edge = GuardedEdge.of(lc)
        self.session = ControllerSession(description or load_robot_description(), solver=solver)
        self.heartbeat = HeartbeatPublisher(self.edge, PROCESS_NAME, DEFAULT_EXPECTED_RATE_HZ)
        self.state_timeout_s = state_timeout_s
        self.published = 0
        self.rejected = 0
        self.stopped = False
        self._monotonic = monotonic
        self._last_state_s: float | None = None
        self._silent = False
        self.edge.subscribe(channels.ROBOT_STATE, self._on_state, in_order=True)
        # a replayed command (older than the newest on its channel) is dropped, not obeyed
        for channel in COMMAND_CHANNELS:
            self.edge.subscribe(channel, self._on_command, in_order=True, same_utime_ok=True)

    @property
    def bad_messages(self) -> int:
        """Messages the guarded edge dropped (decode, checks, replays, unusable states)."""
        return self.edge.rejections.total

    def _on_state(self, channel: str, state: Any) -> None:
        try:
            command = self.session.answer(state)
        except StackError as error:
            raise MessageRefused("refused", str(error)) from error
        self._last_state_s = self._monotonic()
        self._silent = False
        # the drives wait on the command: it goes out before the reports are even built
        self.edge.publish(channels.JOINT_COMMAND, command)
        status, task, events = self.session.report()
        self.edge.publish(channels.CONTROLLER_STATUS, status)
        if task is not None:
            self.edge.publish(channels.TASK_STATUS, task)
        for event in events:
            self.edge.publish(channels.FOOTSTEP_STATUS, event)
        self.published += 1
        self.heartbeat.iteration(self._monotonic(), command.utime)

    def _on_command(self, channel: str, message: Any) -> None:
        outcome = self.session.command(channel, message)
        if not outcome.accepted:
            self.rejected += 1
            LOG.warning("refused a %s command: %s", channel, outcome.reason)
            self.heartbeat.error(f"refused {channel}: {outcome.reason}")

    def check_state_timeout(self) -> None:
        """Damps the drives once ROBOT_STATE has been silent for the timeout."""
        if self._last_state_s is None or self._silent:
            return
        silent_s = self._monotonic() - self._last_state_s
        if silent_s < self.state_timeout_s:
            return
        self._silent = True
        command = self.session.state_lost(silent_s)
        LOG.warning(self.session.mode_reason)
        self.edge.publish(channels.JOINT_COMMAND, command)

    def between_waits(self) -> None:
        """The state timeout is checked after every wait."""
        self.check_state_timeout()


def main(argv: list[str] | None = None) -> int:
    """Run bin/controller."""
    parser = argparse.ArgumentParser(prog=PROCESS_NAME, description=__doc__.split(": ", 1)[1])
    parser.add_argument(
        "--solver", choices=sorted(SOLVERS), default="quadprog", help="QP solver (default quadprog)"
    )
    parser.add_argument(
        "--state-timeout",
        type=float,
        default=DEFAULT_STATE_TIMEOUT_S,
        help="wall time without ROBOT_STATE before damping [s]",
    )
    parser.add_argument("--duration", type=float, help="stop after this many seconds")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format=f"{PROCESS_NAME}: %(message)s")
    try:
        lc = open_lcm()
    except LcmUnavailableError as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
        return 1
    process = ControllerProcess(lc, solver=args.solver, state_timeout_s=args.state_timeout)
    signal.signal(signal.SIGTERM, lambda *_: process.stop())
    signal.signal(signal.SIGINT, lambda *_: process.stop())
    print(
        f"{PROCESS_NAME}: {channels.ROBOT_STATE} -> {channels.JOINT_COMMAND} on {lcm_url()} "
        f"({args.solver})",
        flush=True,
    )
    process.run(args.duration)
    print(
        f"{PROCESS_NAME}: stopped after {process.published} commands, {process.rejected} "
        f"refused commands, {process.bad_messages} bad messages "
        f"({process.edge.rejections.summary() or 'none'})",
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
