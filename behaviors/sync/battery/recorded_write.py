"""One local field write that a replication schedule expects every replica to end up honouring."""

from __future__ import annotations

from typing import Any, NamedTuple

from behaviors.fields.last_modified import LastModified

EXECUTION = 0
"""The node id under which the root's execution fields are recorded."""


class RecordedWrite(NamedTuple):
    """A write of one field: lost unless the field ends with this record or a newer one.

    Attributes:
        writer: the host incarnation that wrote it, e.g. ``op1#2``.
        node_id: the node, or ``EXECUTION`` for the execution fields.
        field: the field's JSON name.
        record: the write's last-modified record.
        value: the value written.
    """

    writer: str
    node_id: int
    field: str
    record: LastModified
    value: Any
