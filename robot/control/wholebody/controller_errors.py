"""The whole-body controller's exceptions."""

from __future__ import annotations

from behaviors.errors import StackError
from robot.command_api.command_errors import CommandRejectedError


class ControllerError(StackError):
    """Base of the whole-body controller's errors."""


class InvalidParameterError(ControllerError, ValueError):
    """A controller parameter that cannot work (not finite, negative, out of its range)."""


class QpFailedError(ControllerError):
    """The QP had no solution this tick."""


__all__ = ["CommandRejectedError", "ControllerError", "InvalidParameterError", "QpFailedError"]
