"""Inspector widget of Spine: where the target pose is, in which frame; its twin chest goal."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
import pinocchio as pin
from operator_ui.twin.frame_references import FrameReference
from operator_ui.twin.twin_overlay import TwinOverlay, frame_axes, leaf_alpha
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.pose_summary import pose_summary

from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition


class SpineActionWidget(ActionNodeWidget):
    """Chest orientation in a frame, or spine joint angles.

    In the twin, CHEST_POSE draws the chest's goal orientation as axes at the chest's origin
    now: the executor sends only the orientation (relative to ``chestParentFrameName``), so the
    pose's position is not drawn. Joint angles draw nothing.
    """

    json_type = SpineActionDefinition.json_type

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        assert isinstance(state, ActionNodeState)
        definition = state.definition
        if definition.mode != "CHEST_POSE":
            return None
        parent = str(definition.chest_parent_frame_name)
        rotation = (
            frames.pose_in_world(parent).rotation
            @ Pose3D.from_record(definition.chest_pose).rotation_matrix()
        )
        goal = pin.SE3(rotation, frames.pose_in_world("Chest").translation)
        alpha = leaf_alpha(state.is_executing)
        note = f"{state.name}: chest orientation goal in {parent}, drawn at the chest"
        return TwinOverlay(frame_axes(goal, f"{state.name} chest goal", alpha), note)

    @classmethod
    def referenced_frames(
        cls, state: NodeState, frames: ReferenceFrameTree
    ) -> tuple[FrameReference, ...]:
        definition = state.definition
        if definition.mode != "CHEST_POSE":
            return ()
        return (FrameReference("chestParentFrameName", str(definition.chest_parent_frame_name)),)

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
