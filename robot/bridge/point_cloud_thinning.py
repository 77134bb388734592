"""Bounding a point cloud's size for the operator link: every k-th point (pure)."""

from __future__ import annotations

import math
import struct

import numpy as np

from lcmtypes import point_cloud_t

MAX_FORWARDED_POINTS = 20000
"""The most points of a cloud the bridge sends operators (about 300 kB with colour)."""

_INT32 = struct.Struct(">i")


def thin_point_cloud(data: bytes, max_points: int = MAX_FORWARDED_POINTS) -> bytes:
    """A ``point_cloud_t``'s bytes with at most ``max_points`` points, evenly strided.

    A cloud within the bound is returned as it came; otherwise every k-th point (and its
    colour) is kept, k the smallest stride that fits, so the cloud keeps its extent. The
    arrays are cut in place in the encoded bytes: decoding a 100 000-point cloud with the
    generated Python code took about 30 ms, which the behavior process's tick cannot spare.

    Raises:
        ValueError: the bytes are not a whole ``point_cloud_t``.
    """
    if max_points <= 0:
        raise ValueError(f"max_points {max_points} must be positive")
    if bytes(data[:8]) != point_cloud_t._get_packed_fingerprint():
        raise ValueError("not a point_cloud_t")
    try:
        offset = 16  # fingerprint, utime
        (name_size,) = _INT32.unpack_from(data, offset)  # with its NUL
        offset += 4 + name_size
        head = offset
        (count,) = _INT32.unpack_from(data, offset)
        offset += 4
        axes = []
        for _ in range(3):
            axes.append(np.frombuffer(data, dtype=">f4", count=count, offset=offset))
            offset += 4 * count
        (colors_size,) = _INT32.unpack_from(data, offset)
        offset += 4
    except (struct.error, ValueError) as error:  # short of a field or of an array
        raise ValueError(f"a truncated point_cloud_t: {error}") from None
    if name_size < 1 or count < 0 or colors_size not in (0, 3 * count):
        raise ValueError(f"a point_cloud_t with {count} points and {colors_size} colour bytes")
    if offset + colors_size != len(data):
        raise ValueError(f"a point_cloud_t of {len(data)} bytes, {offset + colors_size} expected")
    if count <= max_points:
        return bytes(data)
    stride = math.ceil(count / max_points)
    kept = len(range(0, count, stride))
    parts = [bytes(data[:head]), _INT32.pack(kept)]
    parts += [axis[::stride].tobytes() for axis in axes]
    if colors_size:
        colors = np.frombuffer(data, dtype=np.uint8, count=colors_size, offset=offset)
        parts += [_INT32.pack(3 * kept), colors.reshape(-1, 3)[::stride].tobytes()]
    else:
        parts.append(_INT32.pack(0))
    return b"".join(parts)
