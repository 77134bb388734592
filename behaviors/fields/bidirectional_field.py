"""A field either side may write, merged by its last-modified record."""

from __future__ import annotations

from typing import Generic, TypeVar

from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import ModificationStamper

T = TypeVar("T")

NEVER_WRITTEN = LastModified()


class BidirectionalField(Generic[T]):
    """A value plus the record of its last write.

    Used for authored content and for the root's execution fields. Merge granularity is one field:
    two operators editing different fields of one node both keep their edit, and an edit is lost
    only to a newer edit of the same field.
    """

    __slots__ = ("value", "modified")

    def __init__(self, value: T, modified: LastModified | None = None) -> None:
        self.value = value
        self.modified = modified if modified is not None else NEVER_WRITTEN  # immutable

    def write(self, value: T, stamper: ModificationStamper) -> None:
        """A local write: number becomes the highest seen plus one."""
        self.value = value
        self.modified = self.modified.next(stamper.writer_id, stamper.now_s)

    def merge(self, value: T, modified: LastModified) -> bool:
        """Take a received value if its record wins; return whether it did."""
        if modified <= self.modified:
            return False
        self.value = value
        self.modified = modified
        return True

    def __repr__(self) -> str:
        return f"BidirectionalField({self.value!r}, {self.modified})"
