"""Runtime state of the AbilityHandAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.common_values import ANGLE
from behaviors.nodes.motion.ability_hand_action_definition import AbilityHandActionDefinition


class AbilityHandActionState(ActionNodeState[AbilityHandActionDefinition]):
    """Runtime state of an ability hand action: joint error and travel, written by the robot."""

    definition_type = AbilityHandActionDefinition

    joint_error = StatusSpec("jointError", ANGLE, 0.0, "largest actuator error [deg]")
    cumulative_motion = StatusSpec(
        "cumulativeMotion", ANGLE, 0.0, "joint travel since the start [deg]"
    )
