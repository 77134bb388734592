"""A replica's whole state as bytes, so an exact copy of it can be rebuilt at a seek."""

from __future__ import annotations

import copyreg
import io
import pickle
import zlib
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from behaviors.sync.tree_replica import TreeReplica


def _read_only(values: dict[str, Any]) -> Mapping[str, Any]:
    return MappingProxyType(values)


_DISPATCH = {
    **copyreg.dispatch_table,
    MappingProxyType: lambda proxy: (_read_only, (dict(proxy),)),  # records' read-only fields
}


def keyframe_bytes(replica: TreeReplica) -> bytes:
    """Everything the replica holds (its tree, every record, status version, location, hash
    cache and the execution fields), pickled and compressed (zlib level 1).

    Pickled, not encoded as a robot snapshot: restoring a 155-node tree from a snapshot
    decodes, validates and merges every payload (about 13 ms on a loaded core); unpickling
    builds the same objects directly (about 6 ms), at about 14 kB instead of 5 kB a keyframe.
    The bytes never leave the process that made them, so nothing untrusted is unpickled."""
    buffer = io.BytesIO()
    pickler = pickle.Pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL)
    pickler.dispatch_table = _DISPATCH  # type: ignore[misc]
    pickler.dump(replica)
    return zlib.compress(buffer.getvalue(), 1)


def restore(data: bytes) -> TreeReplica:
    """A fresh replica equal to the one ``keyframe_bytes`` captured."""
    replica = pickle.loads(zlib.decompress(data))
    assert isinstance(replica, TreeReplica)
    return replica
