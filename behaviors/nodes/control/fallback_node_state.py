"""Runtime state of the FallbackNode node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.fallback_node_definition import FallbackNodeDefinition
from behaviors.values.scalar_types import Choice


class FallbackNodeState(NodeState[FallbackNodeDefinition]):
    """Runtime state of a fallback. ``phase`` is written by the robot."""

    definition_type = FallbackNodeDefinition

    phase = StatusSpec(
        "phase",
        Choice("IDLE", "TRYING", "CATCHING", "SUCCEEDED"),
        "IDLE",
        "where execution is in the fallback",
    )
