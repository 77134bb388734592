"""Runtime state of the EZGripperAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.common_values import LENGTH
from behaviors.nodes.motion.ez_gripper_action_definition import EZGripperActionDefinition


class EZGripperActionState(ActionNodeState[EZGripperActionDefinition]):
    """Runtime state of a gripper action: the measured aperture, written by the robot."""

    definition_type = EZGripperActionDefinition

    measured_aperture = StatusSpec("measuredAperture", LENGTH, 0.0, "finger opening now [m]")
