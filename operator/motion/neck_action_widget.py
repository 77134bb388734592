"""Inspector widget of Neck: the head target in words."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition


class NeckActionWidget(ActionNodeWidget):
    """Head yaw and pitch over a duration."""

    json_type = NeckActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        pitch, yaw = values["pitchInDegrees"], values["yawInDegrees"]
        dpg.set_value(
            self._tag("target"),
            f"look {abs(pitch):.0f} deg {'down' if pitch >= 0 else 'up'}, "
            f"{abs(yaw):.0f} deg {'left' if yaw >= 0 else 'right'} "
            f"in {values['trajectoryDuration']:.1f} s",
        )
