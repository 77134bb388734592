"""EZ gripper: the parallel gripper to an aperture with a grip-force limit."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import SIDE
from behaviors.values.scalar_types import Number


class EZGripperActionDefinition(ActionNodeDefinition):
    """EZ gripper: the parallel gripper to an aperture with a grip-force limit."""

    json_type = "EZGripperActionDefinition"
    wire_type_byte = 18
    stem = "ez_gripper_action"

    side = FieldSpec("side", SIDE, "RIGHT", "the side the gripper is on")
    aperture = FieldSpec("aperture", Number("m", minimum=0.0), 0.08, "finger opening [m]")
    force_limit = FieldSpec("forceLimit", Number("N", 1, minimum=0.0), 40.0, "grip force limit [N]")
