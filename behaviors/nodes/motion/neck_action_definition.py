"""Neck: head yaw and pitch over a duration, to aim the camera."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import ANGLE, DURATION


class NeckActionDefinition(ActionNodeDefinition):
    """Neck: head yaw and pitch over a duration, to aim the camera."""

    json_type = "NeckActionDefinition"
    wire_type_byte = 13
    stem = "neck_action"

    pitch_in_degrees = FieldSpec("pitchInDegrees", ANGLE, 0.0, "head pitch, positive down [deg]")
    yaw_in_degrees = FieldSpec("yawInDegrees", ANGLE, 0.0, "head yaw, positive left [deg]")
    trajectory_duration = FieldSpec(
        "trajectoryDuration", DURATION, 1.5, "time to reach the target [s]"
    )
