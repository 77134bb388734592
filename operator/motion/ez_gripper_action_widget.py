"""Inspector widget of EZGripper: measured against commanded aperture."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.ez_gripper_action_definition import EZGripperActionDefinition
from behaviors.nodes.motion.ez_gripper_action_state import EZGripperActionState


class EZGripperActionWidget(ActionNodeWidget):
    """A parallel gripper's opening with a force limit."""

    json_type = EZGripperActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("aperture"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, EZGripperActionState)
        values = state.definition.values()
        dpg.set_value(
            self._tag("aperture"),
            f"{values['side']} gripper: measured {state.measured_aperture:.3f} m of "
            f"{values['aperture']:.3f} m, force limit {values['forceLimit']:.0f} N",
        )
