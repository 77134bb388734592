"""Inspector widget of SceneAction: the object it sets up, as the scene has it now."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.frame_references import FrameReference
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.scene_object_summary import scene_object_summary

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition

OBJECT_ACTIONS = ("SETUP_OBJECT", "REFRESH_OBJECT", "FREEZE_OBJECT", "DELETE_OBJECT")


class SceneActionWidget(ActionNodeWidget):
    """Sets up, refreshes, freezes or deletes a scene object; shows that object live."""

    json_type = SceneActionDefinition.json_type

    @classmethod
    def referenced_frames(
        cls, state: NodeState, frames: ReferenceFrameTree
    ) -> tuple[FrameReference, ...]:
        """The object acted on (its frame once the scene has it) and its source frames."""
        values = state.definition.values()
        if values["sceneActionType"] not in OBJECT_ACTIONS:
            return ()  # the whole scene, or the detector's settings
        record = values["sceneObjectDefinition"]
        # an object with no name of its own takes its detection class's
        unnamed = "" if record["objectName"] else record["yoloClassName"]
        named = [
            ("sceneObjectDefinition.objectName", record["objectName"]),
            ("sceneObjectDefinition.yoloClassName", unnamed),
            ("sceneObjectDefinition.frameNameA", record["frameNameA"]),
            ("sceneObjectDefinition.frameNameB", record["frameNameB"]),
        ]
        return tuple(FrameReference(field, str(name)) for field, name in named if name)

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("object"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        name = state.definition.values()["sceneObjectDefinition"]["objectName"]
        text = scene_object_summary(self.ui.client.scene, name) if name else "no object named"
        dpg.set_value(self._tag("object"), text)
