"""The fixed-rate loop of a replica process: clock exchange, sync tick, LCM handling."""

from __future__ import annotations

import select
import time
from collections.abc import Callable
from typing import Any

from behaviors.sync.replica_link import ReplicaLink
from behaviors.sync.sync_tick import LocalWork, SyncTick
from behaviors.sync.tree_snapshot import TreeSnapshot

SYNC_RATE_HZ = 30.0


class ReplicaLoop:
    """Ticks a replica at a fixed rate and handles LCM in between, never blocking longer.

    Args:
        link: the replica's LCM edge.
        agreed_clock: the agreed (robot) time now [s]; by default the link's estimate.
        local_work: the side's work each tick (executor, UI frame, client command).
        rate_hz: ticks per second.
        monotonic: the local clock that paces the loop [s].
        also_handle: more LCM handles to serve while waiting (e.g. the operator link).
    """

    def __init__(
        self,
        link: ReplicaLink,
        agreed_clock: Callable[[], float] | None = None,
        local_work: LocalWork | None = None,
        rate_hz: float = SYNC_RATE_HZ,
        monotonic: Callable[[], float] = time.monotonic,
        also_handle: list[Any] | None = None,
    ) -> None:
        self.link = link
        self.handles = [link.lc, *(also_handle or [])]
        self.sync = SyncTick(link.replica, link.publish, link.scene, link.publish_scene)
        self.local_work = local_work
        self.period_s = 1.0 / rate_hz
        self.monotonic = monotonic
        self.agreed_clock = agreed_clock or (lambda: link.agreed_now(monotonic()))
        self.ticks = 0
        self._next_tick_s = monotonic()

    def step(self) -> TreeSnapshot:
        """Wait for the next tick time (handling LCM meanwhile), then tick once."""
        while True:
            remaining_s = self._next_tick_s - self.monotonic()
            if remaining_s <= 0:
                break
            try:
                self._wait(remaining_s)
            except OSError:
                break  # a signal interrupted the wait; tick now, the caller may be stopping
        self._next_tick_s = max(self._next_tick_s + self.period_s, self.monotonic())
        self.link.ping_if_due()
        snapshot = self.sync.tick(self.agreed_clock(), self.monotonic(), self.local_work)
        self.ticks += 1
        return snapshot

    def _wait(self, timeout_s: float) -> None:
        if len(self.handles) == 1:
            self.handles[0].handle_timeout(max(1, int(timeout_s * 1000)))
            return
        ready, _, _ = select.select(self.handles, [], [], timeout_s)
        for handle in ready:
            handle.handle_timeout(0)

    def run_until(self, done: Callable[[], bool], timeout_s: float | None = None) -> bool:
        """Tick until ``done()`` (True) or the timeout passes (False)."""
        deadline_s = None if timeout_s is None else self.monotonic() + timeout_s
        while not done():
            if deadline_s is not None and self.monotonic() >= deadline_s:
                return False
            self.step()
        return True
