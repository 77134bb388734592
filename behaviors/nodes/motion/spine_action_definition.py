"""Spine: torso by spine joint angles or by a chest pose in a frame; optionally held after."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import DURATION, FRAME_NAME, POSE
from behaviors.values.number_list import NumberList
from behaviors.values.scalar_types import Boolean, Choice


class SpineActionDefinition(ActionNodeDefinition):
    """Spine: torso by spine joint angles or by a chest pose in a frame; optionally held after."""

    json_type = "SpineActionDefinition"
    wire_type_byte = 14
    stem = "spine_action"

    mode = FieldSpec(
        "mode", Choice("JOINT_ANGLES", "CHEST_POSE"), "JOINT_ANGLES", "what the target is"
    )
    joint_angles_in_degrees = FieldSpec(
        "jointAnglesInDegrees",
        NumberList("deg", length=3),
        (0.0,) * 3,
        "spine yaw, pitch, roll [deg]",
    )
    chest_parent_frame_name = FieldSpec(
        "chestParentFrameName", FRAME_NAME, "PelvisZUp", "the frame of the chest pose"
    )
    chest_pose = FieldSpec("chestPose", POSE, POSE.default(), "chest orientation target")
    trajectory_duration = FieldSpec(
        "trajectoryDuration", DURATION, 2.0, "time to reach the target [s]"
    )
    hold_pose_after = FieldSpec(
        "holdPoseAfter", Boolean(), False, "keep the chest anchored in the frame after completion"
    )
