"""Walk: planned footsteps to a goal (or through waypoints), or manually placed footsteps."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import ANGLE, DURATION, FRAME_NAME, LENGTH, POSE
from behaviors.nodes.motion.footstep import FOOTSTEP
from behaviors.values.record import RecordList
from behaviors.values.scalar_types import Choice


class WalkActionDefinition(ActionNodeDefinition):
    """Walk: planned footsteps to a goal (or through waypoints), or manually placed footsteps."""

    json_type = "WalkActionDefinition"
    wire_type_byte = 10
    stem = "walk_action"

    mode = FieldSpec(
        "mode",
        Choice("PLANNER", "MANUAL_FOOTSTEPS"),
        "PLANNER",
        "plan steps to the goal pose, or take the authored footsteps",
    )
    parent_frame_name = FieldSpec(
        "parentFrameName",
        FRAME_NAME,
        "MidFeetZUp",
        "the frame the goal, waypoints and footsteps are in",
    )
    goal_pose = FieldSpec("goalPose", POSE, POSE.default(), "mid-feet goal pose")
    waypoints = FieldSpec(
        "waypoints", RecordList(POSE), (), "mid-feet poses to pass through before the goal"
    )
    footsteps = FieldSpec("footsteps", RecordList(FOOTSTEP), (), "the steps of MANUAL_FOOTSTEPS")
    swing_duration = FieldSpec("swingDuration", DURATION, 0.7, "time a foot is in the air [s]")
    transfer_duration = FieldSpec(
        "transferDuration", DURATION, 0.25, "time weight shifts between feet [s]"
    )
    swing_height = FieldSpec("swingHeight", LENGTH, 0.08, "foot clearance at mid-swing [m]")
    max_step_length = FieldSpec("maxStepLength", LENGTH, 0.35, "the planner's longest step [m]")
    max_step_yaw_in_degrees = FieldSpec(
        "maxStepYawInDegrees", ANGLE, 20.0, "the planner's largest turn per step [deg]"
    )
