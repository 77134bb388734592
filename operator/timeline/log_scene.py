"""The robot's behavior scene as a log holds it at one time, for the twin while a log is shown."""

from __future__ import annotations

from typing import Any

from behaviors.fields.replica_role import ReplicaRole
from behaviors.scene.scene_object import SceneObject
from behaviors.sync import scene_message_codec
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica

MOST_MESSAGES_BACK = 300
"""How far back (scene messages, every replica's) to look for the robot's newest publication: at
30 Hz from each replica, ten seconds of a robot with a few operators."""


def scene_at(messages: list[Any], replica: TreeReplica) -> dict[str, SceneObject]:
    """The scene after the robot's newest publication among ``messages`` (decoded
    ``behavior_scene_t``, oldest first) and the operators' ones after it (their ``frozen``
    toggles), merged as an operator replica following ``replica``'s robot merges them; empty
    when the robot published none there. A message the codec refuses is left out."""
    scene = SceneReplica(replica)
    robot_seen = False
    for message in messages:
        try:
            snapshot = scene_message_codec.decode(bytes(message.encode()))
        except SyncMessageError:
            continue
        robot_seen = robot_seen or snapshot.sender_role is ReplicaRole.ROBOT
        if robot_seen:
            scene.receive(snapshot)
    scene.apply_received(0.0)
    return scene.objects


def is_robot_scene(message: Any) -> bool:
    """Whether a decoded ``behavior_scene_t`` is the robot's."""
    return int(message.sender_role) == int(ReplicaRole.ROBOT)
