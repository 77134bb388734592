"""Scene action: sets up, refreshes, freezes or deletes scene objects, or sets detection."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import DURATION, POSE
from behaviors.nodes.scene.scene_object_definition import SCENE_OBJECT
from behaviors.values.scalar_types import Choice, Integer


class SceneActionDefinition(ActionNodeDefinition):
    """Scene action: sets up, refreshes, freezes or deletes scene objects, or sets detection."""

    json_type = "SceneActionDefinition"
    wire_type_byte = 6
    stem = "scene_action"

    scene_action_type = FieldSpec(
        "sceneActionType",
        Choice(
            "SETUP_OBJECT",
            "REFRESH_OBJECT",
            "FREEZE_OBJECT",
            "DELETE_OBJECT",
            "CLEAR_SCENE",
            "FREEZE_SCENE",
            "CONFIGURE_DETECTION",
        ),
        "SETUP_OBJECT",
        "what to do to the scene",
    )
    scene_object_definition = FieldSpec(
        "sceneObjectDefinition",
        SCENE_OBJECT,
        SCENE_OBJECT.default(),
        "the object set up, refreshed, frozen or deleted",
    )
    timeout = FieldSpec(
        "timeout", DURATION, 5.0, "fail when the object is not established in time [s]"
    )
    minimum_history_size = FieldSpec(
        "minimumHistorySize",
        Integer(minimum=0),
        5,
        "detections needed before an object is accepted",
    )
    nominal_object_pose = FieldSpec(
        "nominalObjectPose",
        POSE,
        POSE.default(),
        "where the object is expected, in World; shown in preview",
    )
