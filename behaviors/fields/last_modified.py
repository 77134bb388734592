"""The last-modified record carried by every bidirectional field."""

from __future__ import annotations

from typing import NamedTuple


class LastModified(NamedTuple):
    """Who last wrote a field, with which modification number, when.

    Ordering is the merge order: a higher modification number wins; equal numbers are a race
    settled by timestamp, then writer id. Every replica compares the same key, so all of them pick
    the same winner. The timestamp is in the agreed frame (robot time, via the clock-offset
    estimator), not the writer's local clock. A tuple, so comparing two is tuple order: cheap,
    since a replica compares thousands per tick.

    Attributes:
        number: monotonic modification number; 0 means never written.
        timestamp_s: time of the write in the agreed time frame [s].
        writer_id: 64-bit id of the replica that wrote.
    """

    number: int = 0
    timestamp_s: float = 0.0
    writer_id: int = 0

    def next(self, writer_id: int, timestamp_s: float) -> LastModified:
        """The record of a local write that follows this one."""
        return LastModified(self.number + 1, timestamp_s, writer_id)
