"""Inspector widget of Fallback: its try group and catch leaves."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.control.action_sequence_widget import leaf_summary
from operator_ui.widgets.node_widget import NodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.fallback_node_definition import FallbackNodeDefinition


class FallbackNodeWidget(NodeWidget):
    """One try group, then a catch sequence: shows which children are which."""

    json_type = FallbackNodeDefinition.json_type

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("branches"), wrap=420)
        dpg.add_text("", parent=parent, tag=self._tag("leaves"), wrap=420)

    def refresh_extras(self, state: NodeState) -> None:
        names = [child.name for child in state.children]
        text = (
            f"try: {names[0]}; catch: {', '.join(names[1:]) or 'none'}"
            if names
            else "no children: add a try group and catch leaves"
        )
        dpg.set_value(self._tag("branches"), text)
        dpg.set_value(self._tag("leaves"), leaf_summary(state))
