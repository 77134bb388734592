"""Screw primitive: hand motion along a screw axis in an object frame, velocity limited."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import ANGLE, FRAME_NAME, LENGTH, POSE, SIDE
from behaviors.values.scalar_types import Number


class ScrewPrimitiveActionDefinition(ActionNodeDefinition):
    """Screw primitive: hand motion along a screw axis in an object frame, velocity limited."""

    json_type = "ScrewPrimitiveActionDefinition"
    wire_type_byte = 12
    stem = "screw_primitive_action"

    side = FieldSpec("side", SIDE, "LEFT", "which hand")
    object_frame_name = FieldSpec(
        "objectFrameName", FRAME_NAME, "", "the frame the screw axis is in, e.g. a lever"
    )
    screw_axis_pose = FieldSpec(
        "screwAxisPose", POSE, POSE.default(), "the axis is this pose's x axis, through its origin"
    )
    translation = FieldSpec("translation", LENGTH, 0.0, "motion along the axis [m]")
    rotation_in_degrees = FieldSpec(
        "rotationInDegrees", ANGLE, 0.0, "rotation about the axis [deg]"
    )
    max_linear_velocity = FieldSpec(
        "maxLinearVelocity", Number("m/s", minimum=0.0), 0.1, "hand speed limit [m/s]"
    )
    max_angular_velocity_in_degrees = FieldSpec(
        "maxAngularVelocityInDegrees",
        Number("deg/s", 2, minimum=0.0),
        30.0,
        "hand turn-rate limit [deg/s]",
    )
