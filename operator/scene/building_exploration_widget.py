"""Inspector widget of BuildingExploration: the structural hook's children and their progress."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.control.action_sequence_widget import leaf_summary
from operator_ui.widgets.node_widget import NodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.building_exploration_definition import BuildingExplorationDefinition


class BuildingExplorationWidget(NodeWidget):
    """A structural grouping for exploring a building: shows its leaves' progress."""

    json_type = BuildingExplorationDefinition.json_type

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("leaves"), wrap=420)

    def refresh_extras(self, state: NodeState) -> None:
        dpg.set_value(self._tag("leaves"), leaf_summary(state))
