"""Leg: one foot to a pose in a frame, standing on the other foot."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import DURATION, FRAME_NAME, POSE, SIDE


class LegActionDefinition(ActionNodeDefinition):
    """Leg: one foot to a pose in a frame, standing on the other foot."""

    json_type = "LegActionDefinition"
    wire_type_byte = 16
    stem = "leg_action"

    side = FieldSpec("side", SIDE, "LEFT", "which foot moves")
    parent_frame_name = FieldSpec(
        "parentFrameName", FRAME_NAME, "MidFeetZUp", "the frame of the foot pose"
    )
    foot_pose = FieldSpec("footPose", POSE, POSE.default(), "sole pose target")
    trajectory_duration = FieldSpec(
        "trajectoryDuration", DURATION, 2.0, "time to reach the target [s]"
    )
