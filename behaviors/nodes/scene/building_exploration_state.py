"""Runtime state of the BuildingExploration node type."""

from __future__ import annotations

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.building_exploration_definition import BuildingExplorationDefinition


class BuildingExplorationState(NodeState):
    """Runtime state of a building exploration; it adds nothing to the base status."""

    definition_type = BuildingExplorationDefinition
