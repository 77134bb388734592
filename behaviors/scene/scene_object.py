"""One object of the behavior scene, as the robot keeps it and operators see it."""

from __future__ import annotations

from behaviors.fields.field_holder import FieldHolder
from behaviors.fields.field_spec import FieldSpec, StatusSpec
from behaviors.nodes.base.common_values import ANGLE, POSE, RATIO
from behaviors.nodes.scene.scene_object_definition import SCENE_OBJECT_TYPES
from behaviors.values.scalar_types import Boolean, Choice, Integer, Number, Text


class SceneObject(FieldHolder):
    """A scene object: what the robot knows of it, and whether it is frozen.

    Written by the robot: everything but ``frozen`` and ``deleteRequested`` (type, frame, pose,
    acceptance, detection history). Written by either side: ``frozen`` (a scene action or an
    operator) and ``deleteRequested`` (an operator asks, and the robot's replica removes the
    object when it merges the request).
    """

    object_type = StatusSpec(
        "objectType", Choice(*SCENE_OBJECT_TYPES), "YOLO_ONLY", "detected only, or a derived object"
    )
    parent_frame_name = StatusSpec("parentFrameName", Text(), "World", "the frame the pose is in")
    pose = StatusSpec("pose", POSE, POSE.default(), "the object's frame in its parent frame")
    is_established = StatusSpec(
        "isEstablished", Boolean(), False, "whether the object passed its acceptance checks"
    )
    history_size = StatusSpec(
        "historySize", Integer(minimum=0), 0, "detections that support the object"
    )
    confidence = StatusSpec("confidence", RATIO, 0.0, "detection confidence, 0 to 1")
    last_seen_time = StatusSpec(
        "lastSeenTime", Number("s"), 0.0, "robot time of the latest supporting detection [s]"
    )
    door_type = StatusSpec(
        "doorType",
        Choice("UNKNOWN", "LEFT_PUSH", "LEFT_PULL", "RIGHT_PUSH", "RIGHT_PULL"),
        "UNKNOWN",
        "a door frame's hinge side and opening direction, as perceived",
    )
    hinge_side = StatusSpec(
        "hingeSide",
        Choice("UNKNOWN", "LEFT", "RIGHT"),
        "UNKNOWN",
        "a door panel's or frame's hinge side seen from the approach; the lever is opposite",
    )
    open_angle_in_degrees = StatusSpec(
        "openAngleInDegrees",
        ANGLE,
        0.0,
        "a door frame's signed panel yaw about its hinge from closed, counter-clockwise "
        "seen from above [deg]",
    )
    frozen = FieldSpec(
        "frozen",
        Boolean(),
        False,
        "frozen by a scene action or an operator: detections stop moving it",
    )
    delete_requested = FieldSpec(
        "deleteRequested",
        Boolean(),
        False,
        "an operator asks the robot to delete the object: the robot's scene removes it",
    )
