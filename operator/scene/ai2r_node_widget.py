"""Inspector widget of AI2R: the reasoning module's status and the checkpoints it may go to."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.node_widget import NodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.checkpoint_node_definition import CheckpointNodeDefinition
from behaviors.nodes.scene.ai2r_node_definition import AI2RNodeDefinition
from behaviors.nodes.scene.ai2r_node_state import AI2RNodeState


class AI2RNodeWidget(NodeWidget):
    """The tree's link to an external reasoning module: its last goto and the jump targets."""

    json_type = AI2RNodeDefinition.json_type

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("requests"), wrap=420)
        dpg.add_text("", parent=parent, tag=self._tag("checkpoints"), wrap=420)

    def refresh_extras(self, state: NodeState) -> None:
        assert isinstance(state, AI2RNodeState)
        dpg.set_value(
            self._tag("requests"),
            f"AI2R: {state.goto_request_count} goto requests, last "
            f"'{state.last_goto_request or 'none'}'",
        )
        tree = self.ui.client.replica.tree
        checkpoints = [
            node.name
            for node in (tree or ())
            if isinstance(node.definition, CheckpointNodeDefinition)
        ]
        dpg.set_value(
            self._tag("checkpoints"), f"checkpoints offered: {', '.join(checkpoints) or 'none'}"
        )
