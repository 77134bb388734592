"""A short digest of a definition's field records, to spot differences without the payload."""

from __future__ import annotations

import struct
import zlib

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.field_holder import FieldHolder

_RECORD = struct.Struct("<qdq")


def content_hash(holder: FieldHolder) -> int:
    """CRC-32 (as a signed 32-bit int) of every bidirectional field's last-modified record.

    A record names one write, and one write one value, so equal records mean equal content: the
    hash needs no values, and it is the same on every host.
    """
    digest = 0
    for field in holder.fields.values():
        if isinstance(field, BidirectionalField):
            record = field.modified
            digest = zlib.crc32(
                _RECORD.pack(record.number, record.timestamp_s, record.writer_id), digest
            )
    return digest - (1 << 32) if digest >= 1 << 31 else digest
