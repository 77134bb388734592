"""Which side of the link a replica is on."""

from __future__ import annotations

import enum


class ReplicaRole(enum.IntEnum):
    """The role of a replica: exactly one robot, any number of operators."""

    ROBOT = 0
    OPERATOR = 1
