"""One replica's published behavior scene as plain, validated objects."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole


@dataclass
class SceneSnapshot:
    """One publication on ``BEHAVIOR_SCENE``: every object of the sender's scene.

    Attributes:
        sender_id: the publishing replica.
        sender_role: robot or operator.
        update_number: the sender's publication count.
        utime: the sender's clock at publication [us].
        objects: object name -> (field values, records of the bidirectional fields).
        robot_id: the robot the sender follows (a robot: itself; 0: none yet).
    """

    sender_id: int
    sender_role: ReplicaRole
    update_number: int
    utime: int
    objects: dict[str, tuple[dict[str, Any], dict[str, LastModified]]] = field(default_factory=dict)
    robot_id: int = 0
