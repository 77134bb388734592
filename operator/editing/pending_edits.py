"""Which of this operator's field edits the robot has confirmed, and which lost a race."""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

from behaviors.fields.last_modified import LastModified


class FieldKey(NamedTuple):
    """One field of one node (node id 0 with an execution field name: the root's control)."""

    node_id: int
    json_name: str


class LostEdit(NamedTuple):
    """An edit of ours that a concurrent one beat: who wrote the winner, and when."""

    writer_id: int
    record: LastModified


class PendingEdits:
    """Tracks local writes until the robot's replica shows a record at least as new.

    The robot's record for a field comes from ``robot_record`` (the robot's last payload or
    execution fields as this operator received them). When that record is ours or newer by
    another writer, the edit is settled: confirmed if the writer is us, lost otherwise.

    Args:
        replica_id: this operator's replica id.
        robot_record: (node id, json name) -> the robot's record of that field.
    """

    def __init__(self, replica_id: int, robot_record: Callable[[FieldKey], LastModified]) -> None:
        self.replica_id = replica_id
        self._robot_record = robot_record
        self._pending: dict[FieldKey, LastModified] = {}
        self.lost: dict[FieldKey, LostEdit] = {}

    def wrote(self, key: FieldKey, record: LastModified) -> None:
        """Note a local write with the record it was stamped with."""
        self._pending[key] = record
        self.lost.pop(key, None)

    def is_pending(self, key: FieldKey) -> bool:
        """Whether the robot has not shown this edit yet."""
        return key in self._pending

    def any_pending(self) -> bool:
        """Whether any edit still waits for the robot."""
        return bool(self._pending)

    def update(self) -> None:
        """Settle the edits the robot now shows (call once per frame)."""
        for key, ours in list(self._pending.items()):
            robot = self._robot_record(key)
            if robot >= ours:
                del self._pending[key]
                if robot.writer_id != self.replica_id:
                    self.lost[key] = LostEdit(robot.writer_id, robot)

    def clear(self) -> None:
        """Drop every entry (the robot they were sent to is gone: another one is followed)."""
        self._pending.clear()
        self.lost.clear()

    def forget(self, keep: Callable[[int], bool]) -> None:
        """Drop entries of nodes that ``keep`` says are gone."""
        for table in (self._pending, self.lost):
            for key in [key for key in table if key.node_id and not keep(key.node_id)]:
                del table[key]  # type: ignore[attr-defined]
