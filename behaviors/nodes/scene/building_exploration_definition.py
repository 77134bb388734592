"""Building exploration: a structural hook for larger exploration behaviors."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.common_values import DURATION
from behaviors.nodes.base.node_definition import NodeDefinition


class BuildingExplorationDefinition(NodeDefinition):
    """Building exploration: a structural hook for larger exploration behaviors.

    Its children are the behaviors exploration may use; it adds a bound on how long it explores.
    """

    json_type = "BuildingExplorationDefinition"
    wire_type_byte = 9
    stem = "building_exploration"

    exploration_time_limit = FieldSpec(
        "explorationTimeLimit", DURATION, 600.0, "stop exploring after this much robot time [s]"
    )
