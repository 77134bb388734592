"""Pelvis: a pelvis pose in a frame over a duration, to reshape reach or stance."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import DURATION, FRAME_NAME, POSE


class PelvisActionDefinition(ActionNodeDefinition):
    """Pelvis: a pelvis pose in a frame over a duration, to reshape reach or stance."""

    json_type = "PelvisActionDefinition"
    wire_type_byte = 15
    stem = "pelvis_action"

    parent_frame_name = FieldSpec(
        "parentFrameName", FRAME_NAME, "MidFeetZUp", "the frame of the pelvis pose"
    )
    pelvis_pose = FieldSpec("pelvisPose", POSE, POSE.default(z=0.9), "pelvis pose target")
    trajectory_duration = FieldSpec(
        "trajectoryDuration", DURATION, 2.0, "time to reach the target [s]"
    )
