"""Runtime state of the LegAction node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition


class LegActionState(PoseTrackingStatus, ActionNodeState[LegActionDefinition]):
    """Runtime state of a leg action: foot tracking error, written by the robot."""

    definition_type = LegActionDefinition
