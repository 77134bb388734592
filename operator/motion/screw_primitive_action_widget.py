"""Inspector widget of ScrewPrimitive: the axis's frame as the scene has it."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.scene_object_summary import scene_object_summary

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.screw_primitive_action_definition import (
    ScrewPrimitiveActionDefinition,
)


class ScrewPrimitiveActionWidget(ActionNodeWidget):
    """Hand motion along a screw axis in an object's frame: shows that object live."""

    json_type = ScrewPrimitiveActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("object"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        frame = values["objectFrameName"]
        motion = f"{values['translation']:.3f} m and {values['rotationInDegrees']:.1f} deg"
        where = scene_object_summary(self.ui.client.scene, frame) if frame else "no frame named"
        dpg.set_value(self._tag("object"), f"{motion} about the axis; {where}")
