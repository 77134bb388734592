"""Runtime state of the WalkAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from behaviors.nodes.motion.footstep import FOOTSTEP
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.values.record import RecordList
from behaviors.values.scalar_types import Integer


class WalkActionState(PoseTrackingStatus, ActionNodeState[WalkActionDefinition]):
    """Runtime state of a walk: its plan, footstep progress and goal error, written by the robot."""

    definition_type = WalkActionDefinition

    total_footsteps = StatusSpec("totalFootsteps", Integer(minimum=0), 0, "steps in the plan")
    completed_footsteps = StatusSpec(
        "completedFootsteps", Integer(minimum=0), 0, "steps the controller has completed"
    )
    planned_footsteps = StatusSpec(
        "plannedFootsteps",
        RecordList(FOOTSTEP),
        (),
        "the steps of the last start, soles in World (what the robot walks, or in preview "
        "would walk)",
    )
