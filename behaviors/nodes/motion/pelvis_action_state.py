"""Runtime state of the PelvisAction node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition


class PelvisActionState(PoseTrackingStatus, ActionNodeState[PelvisActionDefinition]):
    """Runtime state of a pelvis action: pelvis tracking error, written by the robot."""

    definition_type = PelvisActionDefinition
