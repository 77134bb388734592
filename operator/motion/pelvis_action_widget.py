"""Inspector widget of Pelvis: where the target pose is, in which frame; its twin goal."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.twin_overlay import (
    PELVIS_HALF_SIZE_M,
    TwinOverlay,
    box_marker,
    frame_axes,
    goal_in_world,
    leaf_alpha,
    where,
)
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.pose_summary import pose_summary

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition


class PelvisActionWidget(ActionNodeWidget):
    """A pelvis pose in a frame; the tracking line comes from the leaf base.

    In the twin, the pelvis goal resolved in the live frames (as the executor resolves it on
    trigger): a pelvis-sized box with the goal's axes.
    """

    json_type = PelvisActionDefinition.json_type

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        assert isinstance(state, ActionNodeState)
        definition = state.definition
        goal = goal_in_world(frames, definition.pelvis_pose, definition.parent_frame_name)
        alpha = leaf_alpha(state.is_executing)
        label = f"{state.name} pelvis goal"
        markers = (
            box_marker(goal, PELVIS_HALF_SIZE_M, (0.8, 0.8, 0.3, 0.5 * alpha), label),
            *frame_axes(goal, label, alpha),
        )
        return TwinOverlay(markers, f"{state.name}: pelvis goal at {where(goal)}")

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        target = pose_summary(values["pelvisPose"], values["parentFrameName"])
        dpg.set_value(self._tag("target"), target)
