"""LCM message types of the stack, generated from the ``*.lcm`` files in this folder.

The ``*_t.py`` modules are build outputs of ``python -m lcmtypes.build`` (``bin/setup`` runs it).
This module imports every one it finds and re-exports its class, so ``from lcmtypes import
heartbeat_t`` works. The generated code itself relies on that: it refers to a nested type of the
package as ``lcmtypes.vector3d_t``, looked up on this package at call time, so that name must be
the class, not the module of the same name.
"""

from __future__ import annotations

import importlib
import io
import struct
from pathlib import Path
from typing import Any, BinaryIO, Protocol, TypeVar

_PACKAGE_DIR = Path(__file__).resolve().parent


class LcmMessage(Protocol):
    """What every lcm-gen Python class provides."""

    def encode(self) -> bytes: ...

    @staticmethod
    def decode(data: bytes | BinaryIO) -> Any: ...

    @staticmethod
    def _get_packed_fingerprint() -> bytes: ...


MessageT = TypeVar("MessageT", bound=LcmMessage)


class DecodeError(ValueError):
    """Bytes that are not a valid encoding of the expected message type.

    Attributes:
        reason: a short, stable key for counting: ``too-short``, ``wrong-type``,
            ``unknown-fingerprint``, ``truncated``, ``malformed`` or ``trailing-bytes``.
    """

    def __init__(self, message: str, reason: str = "malformed") -> None:
        super().__init__(message)
        self.reason = reason


def _import_generated() -> dict[str, type[Any]]:
    classes: dict[str, type[Any]] = {}
    for path in sorted(_PACKAGE_DIR.glob("*_t.py")):
        module = importlib.import_module(f"{__name__}.{path.stem}")
        # Replaces the submodule attribute that the import just set on this package.
        classes[path.stem] = getattr(module, path.stem)
    return classes


_MESSAGE_TYPES = _import_generated()
globals().update(_MESSAGE_TYPES)


def message_types() -> dict[str, type[Any]]:
    """Return every generated message class by type name, e.g. ``{"heartbeat_t": ...}``."""
    return dict(_MESSAGE_TYPES)


def types_of_fingerprint(fingerprint: bytes) -> list[str]:
    """Return the names of the generated types with this 8-byte fingerprint.

    LCM hashes field names and types, not the struct name, so structs with identical fields share
    a fingerprint (harmless for types that are only ever nested in others).
    """
    return [
        name for name, cls in _MESSAGE_TYPES.items() if cls._get_packed_fingerprint() == fingerprint
    ]


def decode(message_type: type[MessageT], data: bytes) -> MessageT:
    """Decode ``data`` as ``message_type``, strictly.

    Unlike the generated ``decode``, which raises a bare ``ValueError("Decode error")`` for a
    foreign type and silently returns a short string or byte array for a truncated buffer, this
    names the problem: foreign or older type, truncation, or trailing bytes.

    Raises:
        DecodeError: ``data`` is not one complete ``message_type`` message.
    """
    name = message_type.__name__
    expected = message_type._get_packed_fingerprint()
    if len(data) < len(expected):
        raise DecodeError(
            f"{name}: {len(data)} bytes is shorter than the 8-byte fingerprint", "too-short"
        )
    found = bytes(data[: len(expected)])
    if found != expected:
        others = types_of_fingerprint(found)
        what = (
            f"a {' or '.join(others)} message" if others else f"unknown fingerprint 0x{found.hex()}"
        )
        raise DecodeError(
            f"{name}: got {what}, expected fingerprint 0x{expected.hex()} "
            "(wrong channel, or a sender built from another version of the .lcm file?)",
            "wrong-type" if others else "unknown-fingerprint",
        )
    reader = _StrictReader(data)
    try:
        message = message_type.decode(reader)
    except _BadRead as error:
        raise DecodeError(
            f"{name}: {error} in a buffer of {len(data)} bytes", error.reason
        ) from None
    except (struct.error, ValueError) as error:
        raise DecodeError(f"{name}: malformed ({error})") from error
    if reader.tell() != len(data):
        raise DecodeError(
            f"{name}: {len(data) - reader.tell()} trailing bytes after the message",
            "trailing-bytes",
        )
    return message  # type: ignore[no-any-return]


class _BadRead(Exception):
    def __init__(self, message: str, reason: str) -> None:
        super().__init__(message)
        self.reason = reason


class _StrictReader(io.BytesIO):
    # The generated decoders read strings and byte arrays without checking what they got.
    def read(self, size: int | None = -1, /) -> bytes:
        offset = self.tell()
        if size is None or size < 0:
            raise _BadRead(f"malformed, negative length {size} at byte {offset}", "malformed")
        chunk = super().read(size)
        if len(chunk) < size:
            raise _BadRead(
                f"truncated, needed {size} bytes at byte {offset}, {len(chunk)} left", "truncated"
            )
        return chunk


def __getattr__(name: str) -> Any:
    # Only reached for names missing above; it also tells type checkers that the generated
    # classes, unknown to them, exist.
    if name.endswith("_t"):
        source = _PACKAGE_DIR / f"{name}.lcm"
        if source.exists():
            hint = f"{source.name} exists: run python -m lcmtypes.build"
        else:
            known = ", ".join(sorted(_MESSAGE_TYPES)) or "none (run python -m lcmtypes.build)"
            hint = f"known: {known}"
        raise AttributeError(f"no generated message type {name!r} in lcmtypes; {hint}")
    raise AttributeError(f"module 'lcmtypes' has no attribute {name!r}")


__all__ = [
    "DecodeError",
    "LcmMessage",
    "decode",
    "message_types",
    "types_of_fingerprint",
    *_MESSAGE_TYPES,
]
