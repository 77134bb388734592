"""Inspector widget of DoorTraversal: the perceived door type and open angle, the chosen branch."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.frame_references import FrameReference, with_frames_under
from operator_ui.widgets.node_widget import NodeWidget
from operator_ui.widgets.scene_object_summary import scene_object_summary

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.door_traversal_definition import DoorTraversalDefinition
from behaviors.nodes.scene.door_traversal_state import DoorTraversalState


class DoorTraversalWidget(NodeWidget):
    """Chooses a branch from the door frame object: shows what perception sees and the choice."""

    json_type = DoorTraversalDefinition.json_type

    @classmethod
    def referenced_frames(
        cls, state: NodeState, frames: ReferenceFrameTree
    ) -> tuple[FrameReference, ...]:
        """The door frame object and every frame under it in the live frames."""
        name = str(state.definition.values()["doorFrameObjectName"])
        if not name:
            return ()
        return with_frames_under(FrameReference("doorFrameObjectName", name), frames)

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("door"), wrap=420)
        dpg.add_text("", parent=parent, tag=self._tag("branch"), wrap=420)

    def refresh_extras(self, state: NodeState) -> None:
        assert isinstance(state, DoorTraversalState)
        name = state.definition.values()["doorFrameObjectName"]
        perceived = scene_object_summary(self.ui.client.scene, name)
        dpg.set_value(self._tag("door"), f"perceived: {perceived}")
        dpg.set_value(
            self._tag("branch"),
            f"door {state.door_type}, {state.door_opening_state}; "
            f"branch: {state.chosen_branch or 'not chosen yet'}",
        )
