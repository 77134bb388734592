"""Runtime state of the ArmAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.common_values import ANGLE
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition


class ArmActionState(PoseTrackingStatus, ActionNodeState[ArmActionDefinition]):
    """Runtime state of an arm action: joint and palm tracking errors, written by the robot."""

    definition_type = ArmActionDefinition

    joint_error = StatusSpec("jointError", ANGLE, 0.0, "largest joint angle error [deg]")
