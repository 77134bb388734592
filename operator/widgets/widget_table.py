"""The widget table: one inspector widget per node type, keyed by JSON type like the registry."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from operator_ui.control.action_sequence_widget import ActionSequenceWidget
from operator_ui.control.checkpoint_node_widget import CheckpointNodeWidget
from operator_ui.control.condition_node_widget import ConditionNodeWidget
from operator_ui.control.fallback_node_widget import FallbackNodeWidget
from operator_ui.control.goto_node_widget import GotoNodeWidget
from operator_ui.motion.ability_hand_action_widget import AbilityHandActionWidget
from operator_ui.motion.arm_action_widget import ArmActionWidget
from operator_ui.motion.ez_gripper_action_widget import EZGripperActionWidget
from operator_ui.motion.leg_action_widget import LegActionWidget
from operator_ui.motion.mimic_action_widget import MimicActionWidget
from operator_ui.motion.neck_action_widget import NeckActionWidget
from operator_ui.motion.pelvis_action_widget import PelvisActionWidget
from operator_ui.motion.screw_primitive_action_widget import ScrewPrimitiveActionWidget
from operator_ui.motion.spine_action_widget import SpineActionWidget
from operator_ui.motion.wait_action_widget import WaitActionWidget
from operator_ui.motion.walk_action_widget import WalkActionWidget
from operator_ui.scene.ai2r_node_widget import AI2RNodeWidget
from operator_ui.scene.building_exploration_widget import BuildingExplorationWidget
from operator_ui.scene.door_traversal_widget import DoorTraversalWidget
from operator_ui.scene.scene_action_widget import SceneActionWidget
from operator_ui.widgets.node_widget import NodeWidget

from behaviors.registry.node_registry import by_json_type

WIDGETS: Mapping[str, type[NodeWidget]] = MappingProxyType(
    {
        widget.json_type: widget
        for widget in (
            ActionSequenceWidget,
            FallbackNodeWidget,
            ConditionNodeWidget,
            GotoNodeWidget,
            CheckpointNodeWidget,
            SceneActionWidget,
            AI2RNodeWidget,
            DoorTraversalWidget,
            BuildingExplorationWidget,
            WalkActionWidget,
            ArmActionWidget,
            ScrewPrimitiveActionWidget,
            NeckActionWidget,
            SpineActionWidget,
            PelvisActionWidget,
            LegActionWidget,
            AbilityHandActionWidget,
            EZGripperActionWidget,
            WaitActionWidget,
            MimicActionWidget,
        )
    }
)
"""JSON type -> widget class, for every registered node type (a test checks it is complete)."""


def widget_for(json_type: str) -> type[NodeWidget]:
    """The widget of a node type; an unknown type gets the registry's error."""
    by_json_type(json_type)
    return WIDGETS[json_type]
