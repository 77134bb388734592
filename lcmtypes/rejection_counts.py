"""Counts of dropped messages per channel and reason, for logs, heartbeats and tests."""

from __future__ import annotations

from collections import Counter


class RejectionCounts:
    """How many messages a process dropped, by (channel, reason).

    Reasons are short keys: a decode failure's (``truncated``, ``wrong-type``, ...), a check's
    (``non-finite``, ``out-of-range``, ``too-large``), an authentication failure's
    (``unsigned``, ``bad-signature``, ``replayed``, ...) or the handler's refusal.
    """

    def __init__(self) -> None:
        self._counts: Counter[tuple[str, str]] = Counter()
        self.last = ""
        """What the newest drop was, in words."""

    def add(self, channel: str, reason: str, detail: str = "") -> int:
        """Count one drop; returns the count of that channel and reason so far."""
        self._counts[(channel, reason)] += 1
        self.last = f"dropped {channel} ({reason}): {detail}"
        return self._counts[(channel, reason)]

    @property
    def total(self) -> int:
        """Every drop so far."""
        return sum(self._counts.values())

    def of(self, channel: str | None = None, reason: str | None = None) -> int:
        """Drops on ``channel`` (any when None) for ``reason`` (any when None)."""
        return sum(
            count
            for (c, r), count in self._counts.items()
            if (channel is None or c == channel) and (reason is None or r == reason)
        )

    def by_reason(self) -> dict[str, int]:
        """Drops per reason, over every channel."""
        totals: Counter[str] = Counter()
        for (_, reason), count in self._counts.items():
            totals[reason] += count
        return dict(totals)

    def items(self) -> list[tuple[str, str, int]]:
        """(channel, reason, count), most frequent first."""
        return [(c, r, n) for (c, r), n in self._counts.most_common()]

    def summary(self, limit: int = 8) -> str:
        """``CHANNEL reason=N`` for the most frequent pairs, e.g. for a heartbeat."""
        rows = self.items()
        text = ", ".join(f"{c} {r}={n}" for c, r, n in rows[:limit])
        if len(rows) > limit:
            text += f", +{len(rows) - limit} more"
        return text
