"""Inspector widget of Spine: where the target pose is, in which frame."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.pose_summary import pose_summary

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition


class SpineActionWidget(ActionNodeWidget):
    """Chest orientation in a frame, or spine joint angles."""

    json_type = SpineActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        if values["mode"] == "CHEST_POSE":
            text = pose_summary(values["chestPose"], values["chestParentFrameName"])
        else:
            text = f"spine joint angles {list(values['jointAnglesInDegrees'])} deg"
        held = ", held after" if values["holdPoseAfter"] else ""
        dpg.set_value(self._tag("target"), text + held)
