"""The operator link's shared key: a per-user file readable only by its owner."""

from __future__ import annotations

import hashlib
import os
import secrets
import stat
from pathlib import Path

from behaviors.errors import StackError

KEY_VARIABLE = "HUMANOID_OPERATOR_KEY"
KEY_BYTES = 32


class OperatorKeyError(StackError):
    """The operator key file is missing, unreadable, malformed or readable by others."""


def default_key_path() -> Path:
    """``$HUMANOID_OPERATOR_KEY``, else ``humanoid-behavior-stack/operator-link.key`` under
    ``$XDG_CONFIG_HOME`` (or ~/.config)."""
    named = os.environ.get(KEY_VARIABLE)
    if named:
        return Path(named).expanduser()
    config = Path(os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config")
    return config / "humanoid-behavior-stack" / "operator-link.key"


def key_id(key: bytes) -> str:
    """The first 8 hex digits of the key's SHA-256: names a key without revealing it."""
    return hashlib.sha256(key).hexdigest()[:8]


def parse_key(text: str) -> bytes:
    """A key from its hex text (64 hex digits); raises OperatorKeyError."""
    cleaned = text.strip()
    try:
        key = bytes.fromhex(cleaned)
    except ValueError:
        raise OperatorKeyError(
            f"an operator key is {2 * KEY_BYTES} hex digits; got {len(cleaned)} characters "
            "that are not all hex (bin/operator-key show prints one)"
        ) from None
    if len(key) != KEY_BYTES:
        raise OperatorKeyError(f"an operator key is {2 * KEY_BYTES} hex digits; got {len(cleaned)}")
    return key


def load_key(path: Path) -> bytes:
    """Read a key file; it must exist and be readable by its owner only.

    Raises:
        OperatorKeyError: naming the file and the fix.
    """
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise OperatorKeyError(
            f"no operator key at {path}: run bin/operator-key new (bin/setup makes one), or "
            f"bin/operator-key import to use the robot's, or name one with --operator-key or "
            f"{KEY_VARIABLE}"
        ) from None
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise OperatorKeyError(
            f"operator key {path} is readable by others (mode {stat.filemode(mode)}): "
            f"chmod 600 {path}"
        )
    try:
        return parse_key(path.read_text())
    except OperatorKeyError as error:
        raise OperatorKeyError(f"{path}: {error}") from None


def write_key(path: Path, key: bytes) -> None:
    """Write a key file readable by its owner only (atomically: a new file, then a rename)."""
    if len(key) != KEY_BYTES:
        raise OperatorKeyError(f"an operator key is {KEY_BYTES} bytes, got {len(key)}")
    path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(descriptor, "w") as file:
        file.write(key.hex() + "\n")
    os.replace(temporary, path)


def new_key() -> bytes:
    """A fresh random key (``secrets``)."""
    return secrets.token_bytes(KEY_BYTES)
