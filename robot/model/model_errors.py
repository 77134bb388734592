"""Exceptions of the robot model layer: description, worlds and their names."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from behaviors.errors import StackError


class RobotModelError(StackError, ValueError):
    """The robot model, its description or a world is invalid or was asked for something invalid."""


class UnknownNameError(RobotModelError):
    """A name (joint group, sensor, preset, world, parameter, ...) is not known.

    The message names the bad name, suggests the closest known one and lists them all:
    ``unknown joint group 'left_lge'; did you mean 'left_leg'? known: left_arm, left_leg``.

    Attributes:
        kind: what the name was supposed to name, e.g. ``joint group``.
        name: the name that was not found.
        known_names: the names that were known, sorted.
        suggestion: the closest known name, or None when nothing is close.
    """

    def __init__(self, kind: str, name: str, known_names: Iterable[str]) -> None:
        self.kind = kind
        self.name = name
        self.known_names = tuple(sorted(known_names))
        close = difflib.get_close_matches(str(name), self.known_names, n=1)
        self.suggestion: str | None = close[0] if close else None
        known = ", ".join(self.known_names)
        hint = "" if self.suggestion is None else f"; did you mean {self.suggestion!r}?"
        sep = "" if hint else ";"
        super().__init__(f"unknown {kind} {name!r}{hint}{sep} known: {known}")
