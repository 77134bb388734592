"""Inspector widget of Arm: the target in use (preset, joint angles or palm pose in a frame)."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition


class ArmActionWidget(ActionNodeWidget):
    """An arm motion; the tracking line (error against tolerance) comes from the leaf base."""

    json_type = ArmActionDefinition.json_type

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
