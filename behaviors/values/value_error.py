"""The error a value type raises for a bad JSON or LCM value."""

from __future__ import annotations

from behaviors.errors import BehaviorDefinitionError


class InvalidValueError(BehaviorDefinitionError):
    """A value does not fit its field.

    Attributes:
        path: JSON path below the field where the problem is ("" for the field itself).
        reason: what is wrong and how to fix it.
    """

    def __init__(self, reason: str, path: str = "") -> None:
        super().__init__(f"{path}: {reason}" if path else reason)
        self.path = path
        self.reason = reason

    def under(self, prefix: str) -> InvalidValueError:
        """The same error with its path below ``prefix``."""
        return InvalidValueError(self.reason, prefix + self.path)
