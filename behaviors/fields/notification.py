"""A one-shot request from either side, applied exactly once on the robot."""

from __future__ import annotations


class Notification:
    """Requests such as a manual step or a failure reset, counted per sender.

    Every replica counts the requests it has made (``requested``) and sends that count with each
    publication. The robot remembers, per sender, the highest count it has seen; a higher count
    adds that many pending requests. So a lost message only delays a request, and a duplicated
    or reordered snapshot never replays one. A sender heard for the first time starts from the
    count it shows then: those requests were made to an earlier robot.
    """

    __slots__ = ("requested", "_seen", "_pending", "_own_taken")

    def __init__(self) -> None:
        self.requested = 0
        self._seen: dict[int, int] = {}
        self._pending = 0
        self._own_taken = 0

    def request(self) -> int:
        """Make a request on this replica; return how many it has made."""
        self.requested += 1
        return self.requested

    def receive(self, sender_id: int, count: int) -> None:
        """On the robot: take a sender's request count from its snapshot."""
        seen = self._seen.get(sender_id)
        self._seen[sender_id] = max(count, seen if seen is not None else count)
        if seen is not None and count > seen:
            self._pending += count - seen

    def forget(self, sender_id: int) -> None:
        """Drop a sender that went away, so the table does not grow without bound."""
        self._seen.pop(sender_id, None)

    def take(self) -> bool:
        """On the robot: consume one pending request (its own or a peer's) if there is one."""
        if self._own_taken < self.requested:
            self._own_taken += 1
            return True
        if self._pending:
            self._pending -= 1
            return True
        return False

    @property
    def pending(self) -> int:
        """Requests received or made and not yet taken."""
        return self._pending + self.requested - self._own_taken
