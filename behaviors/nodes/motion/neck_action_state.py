"""Runtime state of the NeckAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.common_values import ANGLE
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition


class NeckActionState(ActionNodeState[NeckActionDefinition]):
    """Runtime state of a neck action: joint tracking error, written by the robot."""

    definition_type = NeckActionDefinition

    joint_error = StatusSpec("jointError", ANGLE, 0.0, "largest neck joint error [deg]")
