"""Inspector widget of Walk: footsteps done of the plan, and the goal's frame."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState


class WalkActionWidget(ActionNodeWidget):
    """Manual footsteps or a planned route: shows how far along the plan the robot is."""

    json_type = WalkActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("footsteps"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, WalkActionState)
        values = state.definition.values()
        route = (
            f"{len(values['footsteps'])} manual footsteps"
            if values["mode"] == "MANUAL_FOOTSTEPS"
            else f"to goal in {values['parentFrameName']} via {len(values['waypoints'])} waypoints"
        )
        dpg.set_value(
            self._tag("footsteps"),
            f"{route}; footsteps done {state.completed_footsteps} of {state.total_footsteps}",
        )
