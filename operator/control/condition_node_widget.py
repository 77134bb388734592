"""Inspector widget of Condition: its live result and count."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.frame_references import FrameReference, frame_name_fields
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.node_widget import BAD_COLOR, GOOD_COLOR, STATUS_COLOR

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.condition_node_definition import ConditionNodeDefinition
from behaviors.nodes.control.condition_node_state import ConditionNodeState

FRAME_TESTS = ("PROXIMITY", "CONTAINMENT")
RESULT_COLORS = {"SUCCESS": GOOD_COLOR, "FAILURE": BAD_COLOR, "NONE": STATUS_COLOR}


class ConditionNodeWidget(ActionNodeWidget):
    """A test: the live value is the robot's last result and how often it ran."""

    json_type = ConditionNodeDefinition.json_type

    @classmethod
    def referenced_frames(
        cls, state: NodeState, frames: ReferenceFrameTree
    ) -> tuple[FrameReference, ...]:
        if state.definition.condition_type not in FRAME_TESTS:
            return ()  # a counter or an explicit result names no frame
        return frame_name_fields(state.definition)

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("result"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, ConditionNodeState)
        text = f"live: {state.last_result} after {state.count} evaluations"
        dpg.set_value(self._tag("result"), text)
        dpg.configure_item(self._tag("result"), color=RESULT_COLORS[state.last_result])
