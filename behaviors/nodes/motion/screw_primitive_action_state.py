"""Runtime state of the ScrewPrimitiveAction node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from behaviors.nodes.motion.screw_primitive_action_definition import ScrewPrimitiveActionDefinition


class ScrewPrimitiveActionState(
    PoseTrackingStatus, ActionNodeState[ScrewPrimitiveActionDefinition]
):
    """Runtime state of a screw primitive: hand tracking error, written by the robot."""

    definition_type = ScrewPrimitiveActionDefinition
