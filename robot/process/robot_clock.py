"""Robot time for robot-host processes: the utime of the newest robot state."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from typing import Any

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge

LOG = logging.getLogger(__name__)

MAX_STEP_S = 1.0
"""The furthest a robot state may be ahead of the newest one and still move the clock [s].
States come every few milliseconds of robot time; one from further ahead is refused (a well-formed
state from the far future would otherwise hold robot time there for good), unless a run of them
shows the robot's time really jumped (``UtimeOrder``)."""


class RobotClock:
    """Robot time [s]: the ``utime`` of the newest ``ROBOT_STATE`` (simulation time in sim).

    Until a state arrives (no estimator running, e.g. behavior work without a robot) it counts
    the host's monotonic time from start, and says so once in the log. Replays and states more
    than ``MAX_STEP_S`` ahead are dropped at the guarded edge and counted there; robot time never
    goes back (after a sim reset it waits until the new timeline passes it).

    Args:
        lc: the process's guarded edge (or an LCM handle) to subscribe on.
        monotonic: the fallback clock [s].
    """

    def __init__(self, lc: Any, monotonic: Callable[[], float] = time.monotonic) -> None:
        self._monotonic = monotonic
        self._start_s = monotonic()
        self._latest_us: int | None = None
        self.fallback_reported = False
        GuardedEdge.of(lc).subscribe(
            channels.ROBOT_STATE, self._on_state, in_order=True, max_step_s=MAX_STEP_S
        )

    def _on_state(self, channel: str, state: Any) -> None:
        utime = state.utime
        if self._latest_us is None or utime > self._latest_us:
            self._latest_us = utime

    @property
    def from_robot_state(self) -> bool:
        """Whether the time comes from robot states (rather than the fallback)."""
        return self._latest_us is not None

    def now_s(self) -> float:
        """Robot time now [s]."""
        if self._latest_us is not None:
            return self._latest_us / 1e6
        if not self.fallback_reported:
            self.fallback_reported = True
            LOG.info("no %s yet: robot time counts host time from start", channels.ROBOT_STATE)
        return self._monotonic() - self._start_s
