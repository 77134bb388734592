"""A status field only the robot writes; operators mirror it."""

from __future__ import annotations

from typing import Generic, TypeVar

from behaviors.errors import OwnershipError
from behaviors.fields.replica_role import ReplicaRole

T = TypeVar("T")


class RobotOwnedField(Generic[T]):
    """Robot-authored status (is executing, has failed, progress, logs...).

    There is no arbitration: the robot's latest value is the value. A write from an operator replica
    is a programming error and raises.
    """

    __slots__ = ("value", "fresh")

    def __init__(self, value: T) -> None:
        self.value = value
        self.fresh = False

    def write(self, value: T, role: ReplicaRole) -> None:
        """Write the status; only the robot may."""
        if role is not ReplicaRole.ROBOT:
            raise OwnershipError(
                f"robot-owned status written by the {role.name.lower()} replica; only the robot "
                "writes status, operators request changes through bidirectional fields"
            )
        if value != self.value:
            self.fresh = True
        self.value = value

    def mirror(self, value: T) -> None:
        """Take the robot's value on an operator replica."""
        self.value = value

    def __repr__(self) -> str:
        return f"RobotOwnedField({self.value!r})"
