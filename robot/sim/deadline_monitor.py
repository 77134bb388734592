"""Counts, in real-time mode, every tick whose joint command missed the control period."""

from __future__ import annotations

from collections import OrderedDict
from typing import NamedTuple

# ticks still waiting for an answer; older ones are resolved as misses
PENDING_TICKS = 64


class DeadlineReport(NamedTuple):
    """What the monitor saw [s].

    Attributes:
        ticks: ticks resolved (answered on time, or missed).
        misses: ticks with no command within the deadline (late or never).
        latencies_s: sensors published to command received, of every answered tick, in order;
            late answers included.
    """

    ticks: int
    misses: int
    latencies_s: tuple[float, ...]

    @property
    def miss_rate(self) -> float:
        """Misses per resolved tick; 0 before any."""
        return self.misses / self.ticks if self.ticks else 0.0

    def percentile_s(self, fraction: float) -> float:
        """The latency below which ``fraction`` of the answers came; NaN with none."""
        if not self.latencies_s:
            return float("nan")
        ordered = sorted(self.latencies_s)
        return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


class DeadlineMonitor:
    """Resolves each published tick once: on time if its command came within ``deadline_s``.

    The sim tells it when it publishes a tick's sensors (``published``) and when a command for
    a tick arrives (``answered``), both with the wall clock; a tick not answered by its
    deadline is a miss, found at the next ``published`` or at ``resolve_all``.

    Args:
        deadline_s: the control period a command must arrive within [s].
    """

    def __init__(self, deadline_s: float) -> None:
        if not deadline_s > 0.0:
            raise ValueError(f"deadline must be positive, got {deadline_s} s")
        self.deadline_s = deadline_s
        self._pending: OrderedDict[int, float] = OrderedDict()
        self._published: OrderedDict[int, float] = OrderedDict()
        self._ticks = 0
        self._misses = 0
        self._latencies_s: list[float] = []

    def published(self, utime: int, now_s: float) -> None:
        """The sensors of tick ``utime`` went out at wall time ``now_s``."""
        self._resolve_due(now_s)
        self._pending[utime] = now_s
        self._published[utime] = now_s
        while len(self._published) > PENDING_TICKS:
            self._published.popitem(last=False)
        while len(self._pending) > PENDING_TICKS:
            self._pending.popitem(last=False)
            self._miss()

    def answered(self, utime: int, now_s: float) -> None:
        """A command for tick ``utime`` arrived at wall time ``now_s``; repeats are ignored."""
        sent_s = self._published.pop(utime, None)
        if sent_s is None:
            return
        latency_s = now_s - sent_s
        self._latencies_s.append(latency_s)
        if self._pending.pop(utime, None) is not None:
            if latency_s <= self.deadline_s:
                self._ticks += 1
            else:
                self._miss()

    def resolve_all(self, now_s: float) -> None:
        """Resolves every tick whose deadline has passed by ``now_s``."""
        self._resolve_due(now_s)

    def report(self) -> DeadlineReport:
        """The counts and latencies so far."""
        return DeadlineReport(self._ticks, self._misses, tuple(self._latencies_s))

    def _resolve_due(self, now_s: float) -> None:
        while self._pending:
            utime, sent_s = next(iter(self._pending.items()))
            if now_s - sent_s <= self.deadline_s:
                break
            del self._pending[utime]
            self._miss()

    def _miss(self) -> None:
        self._ticks += 1
        self._misses += 1
