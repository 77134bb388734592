"""The whole-body controller's exceptions."""

from __future__ import annotations

from behaviors.errors import StackError
from robot.command_api.command_errors import CommandRejectedError


class ControllerError(StackError):
    """Base of the whole-body controller's errors."""


class QpFailedError(ControllerError):
    """The QP had no solution this tick."""


__all__ = ["CommandRejectedError", "ControllerError", "QpFailedError"]
