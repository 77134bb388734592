"""Hostile LCM traffic for robustness tests: what a broken or malicious sender could publish."""

from __future__ import annotations

import io
import math
import random
import struct
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import lcmtypes
from lcmtypes.guarded_edge import DEFAULT_MAX_BYTES, MAX_BYTES
from lcmtypes.message_checks import MessageRefused, check_message

KINDS = (
    "random-bytes",
    "garbage-body",
    "truncated",
    "corrupted-length",
    "oversized",
    "non-finite",
    "wrong-type",
    "replay",
)
"""Every kind of message the traffic makes, in the order ``--kinds`` lists them."""
# how often each kind comes, relative to the others: megabyte messages at 1 kHz would only
# measure the loopback's bandwidth
WEIGHTS = {kind: 1.0 for kind in KINDS} | {"oversized": 0.05}
# UDP multicast fragments are reassembled up to LCM's limits; past this the kernel drops them
LARGEST_SENT_BYTES = 2 << 20
BAD_FLOATS = (math.nan, math.inf, -math.inf, 1e308, -1e308, 1e12, -1e12)


class HostileMessage(NamedTuple):
    """One message to publish: where, what, and which kind of attack it is."""

    channel: str
    data: bytes
    kind: str


class HostileTraffic:
    """A seeded, endless stream of hostile messages over the given channels.

    Kinds: random bytes; the channel's fingerprint with a garbage body; a valid message cut
    short; a valid message with a 4-byte field (an array length, a string length, a count)
    overwritten with a negative number; a message just over the channel's size limit; a valid
    message full of NaN, infinities, huge and negative values; a valid message of another type;
    a replay of captured traffic (when some was captured).

    Args:
        channel_types: channel -> lcmtypes class name (``channels.CHANNEL_TYPES`` or a subset).
        seed: the random seed; the same seed gives the same stream.
        captured: (channel, bytes) of real traffic to replay.
        kinds: the kinds to make (default all).
    """

    def __init__(
        self,
        channel_types: Mapping[str, str],
        seed: int = 0,
        captured: Sequence[tuple[str, bytes]] = (),
        kinds: Sequence[str] = KINDS,
    ) -> None:
        unknown = sorted(set(kinds) - set(KINDS))
        if unknown:
            raise ValueError(f"unknown kinds {unknown}; known: {', '.join(KINDS)}")
        if not channel_types:
            raise ValueError("no channels to fuzz")
        self.types = {channel: getattr(lcmtypes, name) for channel, name in channel_types.items()}
        self.channels = sorted(self.types)
        self.random = random.Random(seed)
        self.captured = list(captured)
        self.kinds = list(kinds)
        self._weights = [WEIGHTS[kind] for kind in self.kinds]
        self._all_types = sorted(lcmtypes.message_types().items())

    def next(self) -> HostileMessage:
        """The next message."""
        kind = self.random.choices(self.kinds, self._weights)[0]
        if kind == "replay" and not self.captured:
            kind = "non-finite"
        if kind == "replay":
            channel, data = self.random.choice(self.captured)
            return HostileMessage(channel, data, kind)
        channel = self.random.choice(self.channels)
        cls = self.types[channel]
        return HostileMessage(channel, self._make(kind, channel, cls), kind)

    def _make(self, kind: str, channel: str, cls: type[Any]) -> bytes:
        rng = self.random
        fingerprint = cls._get_packed_fingerprint()
        if kind == "random-bytes":
            return rng.randbytes(rng.randrange(0, 600))
        if kind == "garbage-body":
            return fingerprint + rng.randbytes(rng.randrange(0, 600))
        if kind == "truncated":
            data = self.valid(cls).encode()
            return data[: rng.randrange(0, len(data))]
        if kind == "corrupted-length":
            return self._corrupted_length(cls)
        if kind == "oversized":
            limit = MAX_BYTES.get(channel, DEFAULT_MAX_BYTES)
            size = min(limit + 1 + rng.randrange(0, 1024), LARGEST_SENT_BYTES)
            return fingerprint + bytes(size - len(fingerprint))
        if kind == "non-finite":
            return self._hostile(cls).encode()
        # wrong-type: a well-formed message of some other type (types with the same fields
        # share a fingerprint and would be the right type after all)
        others = [
            other for _, other in self._all_types if other._get_packed_fingerprint() != fingerprint
        ]
        return self.valid(rng.choice(others)).encode()

    def _corrupted_length(self, cls: type[Any]) -> bytes:
        # on a hostile message: where the overwritten field is a value, not a length, the
        # message may still decode, and must still be refused
        data = self._hostile(cls).encode()
        reads = _four_byte_reads(cls, data)
        if not reads:
            return data[: len(data) // 2]
        offset = self.random.choice(reads)
        negative = struct.pack(">i", -self.random.randrange(1, 1 << 31))
        return data[:offset] + negative + data[offset + 4 :]

    def _hostile(self, cls: type[Any]) -> Any:
        # Every one carries a value no sender may send: a non-finite float, or (a type without
        # floats, e.g. controller_mode_t) a negative utime. A well-formed message with plausible
        # values is not hostile traffic but a command, which the robot's own network trusts.
        message = self.valid(cls, hostile=True)
        for _ in range(5):
            try:
                check_message(message)
            except MessageRefused:
                return message
            message = self.valid(cls, hostile=True)
        if "utime" in cls.__slots__:
            message.utime = -self.random.randrange(1, 1 << 62)
        return message

    def valid(self, cls: type[Any], hostile: bool = False, depth: int = 0) -> Any:
        """A message of ``cls`` with random contents; ``hostile`` fills floats with bad values.

        A hostile message holds at least one non-finite float when its type has floats.
        """
        rng = self.random
        message = cls()
        lengths: dict[str, int] = {}
        for dimensions in cls.__dimensions__:
            for dimension in dimensions or []:
                if isinstance(dimension, str):
                    lengths.setdefault(dimension, rng.randrange(0, 4 if depth else 6))
        placed_bad = False
        for name, typename, dimensions in zip(cls.__slots__, cls.__typenames__, cls.__dimensions__):
            if name in lengths:
                setattr(message, name, lengths[name])
                continue
            shape = [lengths[d] if isinstance(d, str) else d for d in dimensions or []]
            value = self._array(typename, shape, hostile, depth)
            if hostile and typename in ("double", "float") and not placed_bad:
                value = _with_nan(value)
                placed_bad = True
            setattr(message, name, value)
        return message

    def _array(self, typename: str, shape: list[int], hostile: bool, depth: int) -> Any:
        if not shape:
            return self._scalar(typename, hostile, depth)
        if typename == "byte" and len(shape) == 1:
            return self.random.randbytes(shape[0])
        return [self._array(typename, shape[1:], hostile, depth) for _ in range(shape[0])]

    def _scalar(self, typename: str, hostile: bool, depth: int) -> Any:
        rng = self.random
        if typename in ("double", "float"):
            if hostile:
                value = rng.choice(BAD_FLOATS)
                return value if typename == "double" or not math.isfinite(value) else 1e30
            return rng.uniform(-10.0, 10.0)
        if typename == "boolean":
            return rng.random() < 0.5
        if typename == "string":
            return "".join(rng.choice("abcXYZ_/é ") for _ in range(rng.randrange(0, 12)))
        if typename == "byte":
            return rng.randrange(0, 256)
        bits = {"int8_t": 8, "int16_t": 16, "int32_t": 32, "int64_t": 64}.get(typename)
        if bits is not None:
            return rng.randrange(-(1 << (bits - 1)), 1 << (bits - 1))
        nested = getattr(lcmtypes, typename.partition(".")[2])
        return self.valid(nested, hostile, depth + 1)


def _with_nan(value: Any) -> Any:
    if isinstance(value, list):
        if not value:
            return value
        return [_with_nan(value[0]), *value[1:]]
    return math.nan


class _RecordingReader(io.BytesIO):
    def __init__(self, data: bytes) -> None:
        super().__init__(data)
        self.four_byte_reads: list[int] = []

    def read(self, size: int | None = -1, /) -> bytes:
        if size == 4:
            self.four_byte_reads.append(self.tell())
        return super().read(size)


def _four_byte_reads(cls: type[Any], data: bytes) -> list[int]:
    # Where the decoder reads 4 bytes at once: array lengths, string lengths, int32 and float
    # fields (reads of whole float arrays are longer and are not listed).
    reader = _RecordingReader(data)
    cls.decode(reader)
    return reader.four_byte_reads
