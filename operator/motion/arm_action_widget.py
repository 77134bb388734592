"""Inspector widget of Arm: the target in use (preset, joint angles or palm pose in a frame)."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.frame_references import FrameReference
from operator_ui.twin.twin_overlay import (
    TwinOverlay,
    goal_in_world,
    leaf_alpha,
    palm_markers,
    where,
)
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition


class ArmActionWidget(ActionNodeWidget):
    """An arm motion; the tracking line (error against tolerance) comes from the leaf base.

    In the twin, a HAND_POSE arm draws its palm goal resolved in the live frames; joint
    targets draw nothing.
    """

    json_type = ArmActionDefinition.json_type

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        assert isinstance(state, ActionNodeState)
        definition = state.definition
        if definition.mode != "HAND_POSE":
            return None
        palm = goal_in_world(frames, definition.palm_pose, definition.palm_parent_frame_name)
        side = str(definition.side)
        alpha = leaf_alpha(state.is_executing)
        note = f"{state.name}: {side.lower()} palm goal at {where(palm)}"
        return TwinOverlay(palm_markers(palm, side, alpha, f"{state.name} palm"), note)

    @classmethod
    def referenced_frames(
        cls, state: NodeState, frames: ReferenceFrameTree
    ) -> tuple[FrameReference, ...]:
        definition = state.definition
        if definition.mode != "HAND_POSE":
            return ()  # joint targets name no frame
        return (FrameReference("palmParentFrameName", str(definition.palm_parent_frame_name)),)

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("target"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        mode = values["mode"]
        if mode == "HAND_POSE":
            pose = values["palmPose"]
            target = (
                f"palm at ({pose['x']:.3f}, {pose['y']:.3f}, {pose['z']:.3f}) "
                f"in {values['palmParentFrameName']}, {values['commandMode']}"
            )
        elif mode == "JOINT_PRESET":
            target = f"preset {values['preset']}"
        else:
            target = f"joint angles {list(values['jointAnglesInDegrees'])} deg"
        dpg.set_value(self._tag("target"), f"{values['side']} arm: {target}")
