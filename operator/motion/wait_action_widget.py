"""Inspector widget of Wait: the robot-time pause and what is left of it."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.nodes.motion.wait_action_state import WaitActionState


class WaitActionWidget(ActionNodeWidget):
    """A pause in robot time."""

    json_type = WaitActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("wait"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, WaitActionState)
        duration = state.definition.values()["waitDuration"]
        left = max(0.0, duration - state.elapsed_execution_time) if state.is_executing else duration
        dpg.set_value(self._tag("wait"), f"waits {duration:.1f} s of robot time; {left:.1f} s left")
