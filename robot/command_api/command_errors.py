"""Why a command is refused: it cannot be done, or it is malformed."""

from __future__ import annotations

from behaviors.errors import StackError


class CommandRejectedError(StackError, ValueError):
    """A command refused whole; the message says what is wrong and the fix."""


class MalformedMessageError(CommandRejectedError):
    """A command field is not finite, not a unit quaternion, or has the wrong size."""
