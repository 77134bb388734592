"""``behavior_scene_t`` bytes <-> SceneSnapshot, validating everything before anything is used."""

from __future__ import annotations

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.replica_role import ReplicaRole
from behaviors.scene.scene_object import SceneObject
from behaviors.sync.replica_message import decode_replica_message
from behaviors.sync.scene_snapshot import SceneSnapshot
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.values.record import lcm_class
from behaviors.values.value_error import InvalidValueError

MAX_OBJECTS = 1000

_SCENE = lcm_class("behavior_scene_t")
_OBJECT = lcm_class("scene_object_t")


def encode(snapshot: SceneSnapshot) -> bytes:
    """The bytes of a scene snapshot."""
    message = _SCENE()
    message.utime = snapshot.utime
    message.sender_id = snapshot.sender_id
    message.sender_role = int(snapshot.sender_role)
    message.update_number = snapshot.update_number
    message.robot_id = snapshot.robot_id
    objects = []
    for name, (values, records) in sorted(snapshot.objects.items()):
        carrier = SceneObject()
        for json_name, value in values.items():
            field = carrier.fields[json_name]
            field.value = value
            if isinstance(field, BidirectionalField):
                field.modified = records[json_name]
        item = _OBJECT()
        item.name = name
        carrier.write_lcm(item)
        objects.append(item)
    message.number_of_objects = len(objects)
    message.objects = objects
    return bytes(message.encode())


def decode(data: bytes) -> SceneSnapshot:
    """A validated scene snapshot from bytes; raises SyncMessageError naming the problem."""
    message = decode_replica_message(_SCENE, data)
    if not 0 <= message.number_of_objects <= MAX_OBJECTS:
        raise SyncMessageError("too-large", f"{message.number_of_objects} scene objects")
    objects = {}
    for item in message.objects:
        if item.name in objects or not item.name:
            raise SyncMessageError("bad-name", f"scene object name {item.name!r} empty or repeated")
        try:
            objects[item.name] = SceneObject.read_lcm(item)
        except (InvalidValueError, UnicodeDecodeError) as error:
            raise SyncMessageError("bad-value", f"scene object {item.name!r}: {error}") from None
    return SceneSnapshot(
        message.sender_id,
        ReplicaRole(message.sender_role),
        message.update_number,
        message.utime,
        objects,
        message.robot_id,
    )
