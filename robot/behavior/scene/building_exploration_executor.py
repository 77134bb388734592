"""Executor of the BuildingExploration node type."""

from __future__ import annotations

from robot.behavior.node_executor import NodeExecutor


class BuildingExplorationExecutor(NodeExecutor):
    """A structural grouping of exploration behaviors; its leaves run in the leaf sequence."""
