"""Runtime state of the MimicAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.common_values import RATIO
from behaviors.nodes.motion.mimic_action_definition import MimicActionDefinition


class MimicActionState(ActionNodeState[MimicActionDefinition]):
    """Runtime state of a mimic action: replay progress, written by the robot."""

    definition_type = MimicActionDefinition

    replay_fraction = StatusSpec("replayFraction", RATIO, 0.0, "fraction of the trajectory played")
