"""A node's child list as replicated: the children it names and the record of its last write."""

from __future__ import annotations

from dataclasses import dataclass

from behaviors.fields.last_modified import LastModified


@dataclass(frozen=True)
class ChildClaims:
    """The child list register of one node.

    It "claims" its children: after concurrent moves a node may be claimed by two lists, and the
    topology resolver decides where it really is, the same way on every replica.

    Attributes:
        children: child ids in order.
        modified: the last write of this list.
    """

    children: tuple[int, ...] = ()
    modified: LastModified = LastModified()

    def merge(self, other: ChildClaims) -> ChildClaims:
        """The winner of the two registers."""
        return other if other.modified > self.modified else self
