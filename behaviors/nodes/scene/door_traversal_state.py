"""Runtime state of the DoorTraversal node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.door_traversal_definition import DoorTraversalDefinition
from behaviors.values.scalar_types import Choice, Text


class DoorTraversalState(NodeState[DoorTraversalDefinition]):
    """Runtime state of a door traversal: the detected door and chosen branch; robot-written."""

    definition_type = DoorTraversalDefinition

    door_opening_state = StatusSpec(
        "doorOpeningState",
        Choice("UNKNOWN", "CLOSED", "AJAR", "OPEN"),
        "UNKNOWN",
        "closed, ajar or open, from the door frame object",
    )
    door_type = StatusSpec(
        "doorType",
        Choice("UNKNOWN", "LEFT_PUSH", "LEFT_PULL", "RIGHT_PUSH", "RIGHT_PULL"),
        "UNKNOWN",
        "hinge side and push or pull, from the door frame object",
    )
    chosen_branch = StatusSpec("chosenBranch", Text(), "", "the child the traversal dispatched to")
