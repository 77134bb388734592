"""Building exploration: a structural hook for larger exploration behaviors."""

from __future__ import annotations

from behaviors.nodes.base.node_definition import NodeDefinition


class BuildingExplorationDefinition(NodeDefinition):
    """Building exploration: a structural hook for larger exploration behaviors."""

    json_type = "BuildingExplorationDefinition"
    stem = "building_exploration"
