"""Inspector widget of Checkpoint: *Go here* makes it the next leaf to execute."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.checkpoint_node_definition import CheckpointNodeDefinition


class CheckpointNodeWidget(ActionNodeWidget):
    """A named landmark; the operator can jump execution to it."""

    json_type = CheckpointNodeDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_button(label="Go here", parent=parent, callback=self._go_here)

    def _go_here(self) -> None:
        tree = self.ui.client.replica.tree
        if tree is None or self.node_id not in tree:
            return
        index = tree.leaves().index(tree.node(self.node_id))
        self.ui.act(
            lambda: self.ui.write_field(0, "nextExecutionIndex", index),
            f"next leaf: checkpoint at index {index}",
        )
