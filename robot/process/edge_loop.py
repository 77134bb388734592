"""The message loop of a process that owns a guarded edge."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


class EdgeLoop:
    """Handles the edge's messages until ``stop`` or a duration, checking ``between_waits``.

    A subclass sets ``edge`` (its ``GuardedEdge``), ``stopped`` (False) and ``_monotonic`` (the
    wall clock of ``run``'s duration) in its constructor, and ``handle_timeout_ms``: short
    enough that a stop from a signal handler, the duration and ``between_waits`` are noticed
    promptly.
    """

    edge: Any
    stopped: bool
    _monotonic: Callable[[], float]
    handle_timeout_ms = 100

    def handle_pending(self) -> int:
        """Handles every message already received, without waiting; returns how many."""
        handled = 0
        while self.edge.handle_timeout(0) > 0:
            handled += 1
        return handled

    def stop(self) -> None:
        """Ends ``run`` after the current message (safe from a signal handler)."""
        self.stopped = True

    def between_waits(self) -> None:
        """What the process checks after every wait (nothing unless overridden)."""

    def run(self, duration_s: float | None = None) -> None:
        """Handles messages as they come until ``stop`` or the duration is over.

        Args:
            duration_s: stop after this much wall time [s]; None runs until ``stop``.
        """
        end_s = None if duration_s is None else self._monotonic() + duration_s
        while not self.stopped and (end_s is None or self._monotonic() < end_s):
            try:
                self.edge.handle_timeout(self.handle_timeout_ms)
            except OSError:
                continue  # a signal interrupted LCM's select; a stop has set ``stopped`` first
            self.between_waits()
