"""Runtime state of the BuildingExploration node type."""

from __future__ import annotations

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.building_exploration_definition import BuildingExplorationDefinition


class BuildingExplorationState(NodeState[BuildingExplorationDefinition]):
    """Runtime state of a building exploration: the base status, written by the robot."""

    definition_type = BuildingExplorationDefinition
