"""Inspector widget of Goto: where it jumps to, resolved against the live tree."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.node_widget import BAD_COLOR, STATUS_COLOR

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.goto_node_definition import GotoNodeDefinition
from behaviors.tree.node_references import NEXT, resolve_goto


class GotoNodeWidget(ActionNodeWidget):
    """Moves the next execution index; shows the node it names, or that it is missing."""

    json_type = GotoNodeDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        tree = self.ui.client.replica.tree
        target = str(state.definition.values()["nodeToGoto"])
        if target == NEXT:
            text, color = "jumps to the next leaf", STATUS_COLOR
        elif tree is not None and resolve_goto(tree.root.definition, target) is not None:
            text, color = f"jumps to '{target}'", STATUS_COLOR
        else:
            text, color = f"no node named '{target}': this goto will fail", BAD_COLOR
        dpg.set_value(self._tag("target"), text)
        dpg.configure_item(self._tag("target"), color=color)
