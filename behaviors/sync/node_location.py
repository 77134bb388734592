"""Where a node is: its parent and its place among the siblings, as one replicated register."""

from __future__ import annotations

from typing import NamedTuple

from behaviors.fields.last_modified import LastModified

DELETED = -1
"""The parent id of a deleted node (its register is then a tombstone)."""

NO_PARENT = 0
"""The parent id of a node not placed anywhere yet (a root, or a node never located)."""


class NodeLocation(NamedTuple):
    """A node's location register, the unit in which topology replicates.

    Each node's location is a last-writer-wins register of its own, so a node is always in one
    place however moves race; a child list is the siblings ordered by position. Moving a node
    writes only its own register, so a concurrent insert or move under the same parent cannot
    erase it. The previous parent lets a move that closed a cycle be undone.

    Attributes:
        parent_id: the parent's id; DELETED for a tombstone.
        position: sort key among the siblings (ties: node id).
        modified: the last write of this register.
        previous_parent_id: where the last write moved the node from.
        previous_position: its position there.
    """

    parent_id: int = NO_PARENT
    position: float = 0.0
    modified: LastModified = LastModified()
    previous_parent_id: int = NO_PARENT
    previous_position: float = 0.0

    def merge(self, other: NodeLocation) -> NodeLocation:
        """The winner of the two registers."""
        return other if other.modified > self.modified else self

    def moved(self, parent_id: int, position: float, writer_id: int, now_s: float) -> NodeLocation:
        """The register after a local move to ``parent_id`` at ``position``."""
        return NodeLocation(
            parent_id, position, self.modified.next(writer_id, now_s), self.parent_id, self.position
        )
