"""The node inspector: the selected node's widget from the widget table."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel
from operator_ui.widgets.node_widget import NodeWidget
from operator_ui.widgets.widget_table import widget_for


class InspectorPanel(Panel):
    """Builds the selected node's widget when the selection changes; refreshes it each frame."""

    tag = window_tags.INSPECTOR
    title = "Node inspector"

    def __init__(self, ui: Any) -> None:
        super().__init__(ui)
        self.widget: NodeWidget | None = None

    def build_content(self) -> None:
        self.widget = None
        dpg.add_text("select a node in the behavior tree", tag="inspector-empty")
        dpg.add_group(tag="inspector-body")

    def draw(self) -> None:
        state = self.ui.selected()
        if state is None:
            if self.widget is not None:
                dpg.delete_item("inspector-body", children_only=True)
                self.widget = None
            dpg.configure_item("inspector-empty", show=True)
            return
        dpg.configure_item("inspector-empty", show=False)
        if self.widget is None or self.widget.node_id != state.id:
            dpg.delete_item("inspector-body", children_only=True)
            self.widget = widget_for(state.definition.json_type)(self.ui, "inspector-body", state)
        self.widget.refresh(state)

    def state(self) -> dict[str, Any]:
        if self.widget is None:
            return {"node": None}
        tree = self.ui.client.replica.tree
        path = (
            tree.path_of(tree.node(self.widget.node_id))
            if tree is not None and self.widget.node_id in tree
            else None
        )
        return {"node": path, "widget": type(self.widget).__name__, **self.widget.state()}
