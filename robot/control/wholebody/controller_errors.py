"""The whole-body controller's exceptions."""

from __future__ import annotations

from behaviors.errors import StackError


class ControllerError(StackError):
    """Base of the whole-body controller's errors."""


class CommandRejectedError(ControllerError, ValueError):
    """A command the controller refuses whole; the message says what is wrong and the fix."""


class QpFailedError(ControllerError):
    """The QP had no solution this tick."""
