"""Exceptions of the reference-frame layer."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from behaviors.errors import StackError


class FrameError(StackError, ValueError):
    """A frame operation is invalid (duplicate name, bad transform, removal of a parent, ...)."""


class UnknownFrameError(FrameError):
    """A frame name is not in the tree.

    The message names the bad name, suggests the closest known name and lists the known ones:
    ``unknown frame 'door_pnael'; did you mean 'door_panel'? known: Chest, World, door_panel``.

    Attributes:
        name: the name that was not found.
        known_names: the names that were known, sorted.
        suggestion: the closest known name, or None when nothing is close.
    """

    def __init__(self, name: str, known_names: Iterable[str], context: str = "") -> None:
        self.name = name
        self.known_names = tuple(sorted(known_names))
        close = difflib.get_close_matches(str(name), self.known_names, n=1)
        self.suggestion: str | None = close[0] if close else None
        known = ", ".join(self.known_names)
        if self.suggestion is None:
            message = f"unknown frame {name!r}; known: {known}"
        else:
            message = f"unknown frame {name!r}; did you mean {self.suggestion!r}? known: {known}"
        super().__init__(f"{context}: {message}" if context else message)
