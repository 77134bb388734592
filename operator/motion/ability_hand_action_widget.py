"""Inspector widget of AbilityHand: the finger targets in use and the grasp's progress."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.ability_hand_action_definition import AbilityHandActionDefinition
from behaviors.nodes.motion.ability_hand_action_state import AbilityHandActionState

FINGERS = ("index", "middle", "ring", "pinky", "thumb flexor", "thumb rotator")
"""The six actuators in the order of ``jointTargetsInDegrees``."""


class AbilityHandActionWidget(ActionNodeWidget):
    """Grip preset or per-finger targets; shows each finger's target and the joint error."""

    json_type = AbilityHandActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("fingers"), wrap=420)
        dpg.add_text("", parent=parent, tag=self._tag("grasp"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, AbilityHandActionState)
        values = state.definition.values()
        if values["mode"] == "PRESET":
            fingers = f"grip preset {values['grip']}"
        else:
            fingers = ", ".join(
                f"{finger} {target:.0f} deg"
                for finger, target in zip(FINGERS, values["jointTargetsInDegrees"])
            )
        dpg.set_value(self._tag("fingers"), f"{values['side']} hand: {fingers}")
        dpg.set_value(
            self._tag("grasp"),
            f"joint error {state.joint_error:.1f} deg, travel {state.cumulative_motion:.0f} deg "
            f"(completion by {values['completion']})",
        )
