"""What a scene action sets up: the kind of scene object and how to build it."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.common_values import FRAME_NAME, LENGTH
from behaviors.values.record import Record
from behaviors.values.scalar_types import Choice, Integer, Text

SCENE_OBJECT_TYPES = (
    "YOLO_ONLY",
    "DOOR_PANEL",
    "DOOR_FRAME",
    "APPROACH_FRAME",
    "HYBRID_FRAME",
    "APPROACH_TABLE",
)

SCENE_OBJECT = Record(
    "scene_object_definition_t",
    (
        FieldSpec(
            "objectType",
            Choice(*SCENE_OBJECT_TYPES),
            "YOLO_ONLY",
            "detected only, a derived door panel or frame, a composite frame, or a table edge",
        ),
        FieldSpec(
            "objectName",
            Text(),
            "",
            "the object's frame name in the scene; empty means the detection class name",
        ),
        FieldSpec("yoloModelName", Text(), "", "the detection model, for detected objects"),
        FieldSpec("yoloClassName", Text(), "", "the detection class, for detected objects"),
        FieldSpec(
            "frameNameA",
            FRAME_NAME,
            "",
            "first source frame (approach: from; hybrid: position; door panel: mechanism)",
        ),
        FieldSpec(
            "frameNameB",
            FRAME_NAME,
            "",
            "second source frame (approach: toward; hybrid: orientation; door panel: panel)",
        ),
        FieldSpec("approachDistance", LENGTH, 0.6, "an approach frame stops this short of B [m]"),
        FieldSpec(
            "pointThreshold",
            Integer(minimum=1),
            40,
            "depth points in a capsule that count as a surface",
        ),
        FieldSpec("searchLimit", LENGTH, 1.5, "how far a capsule sweep searches [m]"),
    ),
)
"""The ``sceneObjectDefinition`` of a scene action."""
