"""A one-shot request from either side, applied exactly once on the robot."""

from __future__ import annotations


class Notification:
    """A request such as a manual step or a failure reset.

    Each request carries a sequence number chosen by its sender. The robot applies a request once,
    when it sees a sequence number it has not applied yet; a later snapshot carrying the same number
    never replays it.
    """

    __slots__ = ("requested", "applied")

    def __init__(self) -> None:
        self.requested = 0
        self.applied = 0

    def request(self) -> int:
        """Raise a new request locally; return its sequence number."""
        self.requested = max(self.requested, self.applied) + 1
        return self.requested

    def receive(self, sequence: int) -> None:
        """Record a request seen in a peer's snapshot."""
        self.requested = max(self.requested, sequence)

    def poll(self) -> bool:
        """On the robot: whether a request is pending; marks it applied."""
        if self.requested > self.applied:
            self.applied = self.requested
            return True
        return False

    @property
    def pending(self) -> bool:
        """Whether a request has not been applied yet."""
        return self.requested > self.applied
