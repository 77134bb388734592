"""Inspector widget of Leg: where the target pose is, in which frame; its twin foot goal."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.twin_overlay import (
    SIDE_RGB,
    TwinOverlay,
    goal_in_world,
    leaf_alpha,
    sole_marker,
    where,
)
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.pose_summary import pose_summary

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition


class LegActionWidget(ActionNodeWidget):
    """A single foot pose in a frame; the tracking line comes from the leaf base.

    In the twin, the sole goal resolved in the live frames (as the executor resolves it on
    trigger), a sole-sized box in the foot's colour.
    """

    json_type = LegActionDefinition.json_type

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        assert isinstance(state, ActionNodeState)
        definition = state.definition
        goal = goal_in_world(frames, definition.foot_pose, definition.parent_frame_name)
        side = str(definition.side)
        alpha = leaf_alpha(state.is_executing)
        marker = sole_marker(goal, (*SIDE_RGB[side], alpha), f"{state.name} sole goal")
        return TwinOverlay((marker,), f"{state.name}: {side.lower()} sole goal at {where(goal)}")

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        target = pose_summary(values["footPose"], values["parentFrameName"])
        dpg.set_value(self._tag("target"), target)
