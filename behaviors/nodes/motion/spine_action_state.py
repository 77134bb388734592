"""Runtime state of the SpineAction node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition


class SpineActionState(PoseTrackingStatus, ActionNodeState[SpineActionDefinition]):
    """Runtime state of a spine action: torso tracking error, written by the robot."""

    definition_type = SpineActionDefinition
