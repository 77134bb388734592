"""Arm: a joint preset, joint angles, or a palm pose in a frame solved by inverse kinematics."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import ANGLE, DURATION, FRAME_NAME, LENGTH, POSE, SIDE
from behaviors.values.number_list import NumberList
from behaviors.values.scalar_types import Choice


class ArmActionDefinition(ActionNodeDefinition):
    """Arm: a joint preset, joint angles, or a palm pose in a frame solved by inverse kinematics."""

    json_type = "ArmActionDefinition"
    wire_type_byte = 11
    stem = "arm_action"

    side = FieldSpec("side", SIDE, "LEFT", "which arm")
    mode = FieldSpec(
        "mode",
        Choice("JOINT_PRESET", "JOINT_ANGLES", "HAND_POSE"),
        "JOINT_PRESET",
        "what the target is",
    )
    preset = FieldSpec(
        "preset",
        Choice("HOME", "READY", "TUCKED", "ARMS_UP", "WAVE"),
        "HOME",
        "the joint preset of JOINT_PRESET",
    )
    joint_angles_in_degrees = FieldSpec(
        "jointAnglesInDegrees",
        NumberList("deg", length=7),
        (0.0,) * 7,
        "shoulder to wrist, for JOINT_ANGLES [deg]",
    )
    palm_parent_frame_name = FieldSpec(
        "palmParentFrameName", FRAME_NAME, "Chest", "the frame of the palm pose"
    )
    palm_pose = FieldSpec("palmPose", POSE, POSE.default(), "palm pose of HAND_POSE")
    command_mode = FieldSpec(
        "commandMode",
        Choice("JOINT_SPACE", "HYBRID"),
        "JOINT_SPACE",
        "track the IK solution in joint space, or hybrid with task space",
    )
    trajectory_duration = FieldSpec(
        "trajectoryDuration", DURATION, 2.0, "time to reach the target [s]"
    )
    position_tolerance = FieldSpec(
        "positionTolerance", LENGTH, 0.03, "palm position error accepted at the end [m]"
    )
    orientation_tolerance_in_degrees = FieldSpec(
        "orientationToleranceInDegrees",
        ANGLE,
        10.0,
        "palm orientation error accepted at the end [deg]",
    )
