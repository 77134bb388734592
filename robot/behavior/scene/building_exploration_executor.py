"""Executor of the BuildingExploration node type."""

from __future__ import annotations

from behaviors.nodes.scene.building_exploration_state import BuildingExplorationState
from robot.behavior.node_executor import NodeExecutor


class BuildingExplorationExecutor(NodeExecutor[BuildingExplorationState]):
    """A structural grouping of exploration behaviors; its leaves run in the leaf sequence."""
