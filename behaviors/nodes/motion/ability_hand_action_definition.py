"""Ability hand: the six-actuator dexterous hand by grip preset or joint targets."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import ANGLE, DURATION, SIDE
from behaviors.values.number_list import NumberList
from behaviors.values.scalar_types import Boolean, Choice


class AbilityHandActionDefinition(ActionNodeDefinition):
    """Ability hand: the six-actuator dexterous hand by grip preset or joint targets."""

    json_type = "AbilityHandActionDefinition"
    wire_type_byte = 17
    stem = "ability_hand_action"

    side = FieldSpec("side", SIDE, "LEFT", "the side the dexterous hand is on")
    mode = FieldSpec("mode", Choice("PRESET", "JOINT_TARGETS"), "PRESET", "what the target is")
    grip = FieldSpec(
        "grip",
        Choice("OPEN", "CLOSE", "PINCH", "POINT", "RELAX"),
        "OPEN",
        "the grip preset of PRESET",
    )
    joint_targets_in_degrees = FieldSpec(
        "jointTargetsInDegrees",
        NumberList("deg", length=6),
        (0.0,) * 6,
        "index, middle, ring, pinky, thumb flexor, thumb rotator [deg]",
    )
    joint_velocities_in_degrees_per_second = FieldSpec(
        "jointVelocitiesInDegreesPerSecond",
        NumberList("deg/s", length=6, decimals=2),
        (120.0,) * 6,
        "actuator speed limits [deg/s]",
    )
    completion = FieldSpec(
        "completion",
        Choice("WAIT", "TOLERANCE", "CUMULATIVE_MOTION"),
        "TOLERANCE",
        "done after a wait, within tolerance, or after moving this much",
    )
    wait_duration = FieldSpec("waitDuration", DURATION, 1.0, "the wait of WAIT [s]")
    tolerance_in_degrees = FieldSpec(
        "toleranceInDegrees", ANGLE, 5.0, "per-joint error accepted by TOLERANCE [deg]"
    )
    cumulative_motion_in_degrees = FieldSpec(
        "cumulativeMotionInDegrees", ANGLE, 90.0, "total joint travel of CUMULATIVE_MOTION [deg]"
    )
    wiggle_on_stall = FieldSpec(
        "wiggleOnStall", Boolean(), True, "wiggle the fingers when the grasp stalls"
    )
