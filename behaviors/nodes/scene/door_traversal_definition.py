"""Door traversal: chooses the authored branch from the detected door."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.common_values import ANGLE
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.values.scalar_types import Text


class DoorTraversalDefinition(NodeDefinition):
    """Door traversal: chooses the authored branch from the detected door.

    The children before the branches approach the door and set up the door frame object; the four
    branch children (named by the branch fields) handle one hinge side and opening direction each.
    The traversal reads hinge side, push or pull, and open angle from the door frame object, runs
    the matching branch from its checkpoint named Closed, Ajar or Open, and skips the other
    branches.
    """

    json_type = "DoorTraversalDefinition"
    wire_type_byte = 8
    stem = "door_traversal"

    door_frame_object_name = FieldSpec(
        "doorFrameObjectName",
        Text(),
        "DoorFrame",
        "the scene object whose door type and angle decide",
    )
    ajar_angle_in_degrees = FieldSpec(
        "ajarAngleInDegrees", ANGLE, 5.0, "a door open more than this is ajar [deg]"
    )
    open_angle_in_degrees = FieldSpec(
        "openAngleInDegrees", ANGLE, 60.0, "a door open more than this is open [deg]"
    )
    left_push_branch = FieldSpec(
        "leftPushBranch",
        Text(),
        "door/LeftPushDoor.json",
        "the child for a door hinged on the left that opens away",
    )
    left_pull_branch = FieldSpec(
        "leftPullBranch",
        Text(),
        "door/LeftPullDoor.json",
        "the child for a door hinged on the left that opens toward us",
    )
    right_push_branch = FieldSpec(
        "rightPushBranch",
        Text(),
        "door/RightPushDoor.json",
        "the child for a door hinged on the right that opens away",
    )
    right_pull_branch = FieldSpec(
        "rightPullBranch",
        Text(),
        "door/RightPullDoor.json",
        "the child for a door hinged on the right that opens toward us",
    )
