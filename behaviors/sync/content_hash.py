"""A short digest of a definition's field records, to spot differences without the payload."""

from __future__ import annotations

import functools
import struct
import zlib
from itertools import chain

from behaviors.fields.field_holder import FieldHolder


@functools.cache
def _records_struct(count: int) -> struct.Struct:
    return struct.Struct("<" + "qdq" * count)


def content_hash(holder: FieldHolder) -> int:
    """CRC-32 (as a signed 32-bit int) of every bidirectional field's last-modified record.

    A record names one write, and one write one value, so equal records mean equal content: the
    hash needs no values, and it is the same on every host. The records are packed one after
    the other (number, timestamp, writer, little-endian) and hashed in one pass.
    """
    fields = holder.fields
    names = holder.bidirectional_names
    packed = _records_struct(len(names)).pack(
        *chain.from_iterable(fields[name].modified for name in names)  # type: ignore[union-attr]
    )
    digest = zlib.crc32(packed)
    return digest - (1 << 32) if digest >= 1 << 31 else digest
