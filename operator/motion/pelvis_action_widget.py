"""Inspector widget of Pelvis: where the target pose is, in which frame."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.pose_summary import pose_summary

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition


class PelvisActionWidget(ActionNodeWidget):
    """A pelvis pose in a frame; the tracking line comes from the leaf base."""

    json_type = PelvisActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        target = pose_summary(values["pelvisPose"], values["parentFrameName"])
        dpg.set_value(self._tag("target"), target)
