"""Inspector widget of SceneAction: the object it sets up, as the scene has it now."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.scene_object_summary import scene_object_summary

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition


class SceneActionWidget(ActionNodeWidget):
    """Sets up, refreshes, freezes or deletes a scene object; shows that object live."""

    json_type = SceneActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("object"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        name = state.definition.values()["sceneObjectDefinition"]["objectName"]
        text = scene_object_summary(self.ui.client.scene, name) if name else "no object named"
        dpg.set_value(self._tag("object"), text)
