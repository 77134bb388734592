"""Why a command is refused: it cannot be done, or it is malformed."""

from __future__ import annotations

import pinocchio as pin

from behaviors.errors import StackError


class CommandRejectedError(StackError, ValueError):
    """A command refused whole; the message says what is wrong and the fix."""


class MalformedMessageError(CommandRejectedError):
    """A command field is not finite, not a unit quaternion, or has the wrong size."""


class OutOfReachError(CommandRejectedError):
    """A well-formed command beyond what the robot can do; shown on its task as refused.

    Attributes:
        task: the task (``TASK_NAMES``) the command was for.
        target_in_world: the pose it asked for, for the task's error report.
    """

    def __init__(self, message: str, task: str, target_in_world: pin.SE3) -> None:
        super().__init__(message)
        self.task = task
        self.target_in_world = pin.SE3(target_in_world)


class CommandLimitsError(StackError, ValueError):
    """A set of command limits that cannot be right (not finite, negative, an empty box)."""
