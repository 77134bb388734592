"""The error for a tree message that cannot be applied."""

from __future__ import annotations

from behaviors.errors import StackError


class SyncMessageError(StackError):
    """A received tree message is malformed or not for us; it is dropped whole.

    Attributes:
        reason: a short, stable key for counting (e.g. ``decode``, ``unknown-type``).
        detail: what exactly was wrong.
    """

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail
