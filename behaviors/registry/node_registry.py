"""The node registry: one row per node type, the table every side keys its parts by."""

from __future__ import annotations

import difflib
from collections.abc import Iterator

from behaviors.errors import BehaviorDefinitionError
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.control.action_sequence_state import ActionSequenceState
from behaviors.nodes.control.checkpoint_node_definition import CheckpointNodeDefinition
from behaviors.nodes.control.checkpoint_node_state import CheckpointNodeState
from behaviors.nodes.control.condition_node_definition import ConditionNodeDefinition
from behaviors.nodes.control.condition_node_state import ConditionNodeState
from behaviors.nodes.control.fallback_node_definition import FallbackNodeDefinition
from behaviors.nodes.control.fallback_node_state import FallbackNodeState
from behaviors.nodes.control.goto_node_definition import GotoNodeDefinition
from behaviors.nodes.control.goto_node_state import GotoNodeState
from behaviors.nodes.motion.ability_hand_action_definition import AbilityHandActionDefinition
from behaviors.nodes.motion.ability_hand_action_state import AbilityHandActionState
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.arm_action_state import ArmActionState
from behaviors.nodes.motion.ez_gripper_action_definition import EZGripperActionDefinition
from behaviors.nodes.motion.ez_gripper_action_state import EZGripperActionState
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition
from behaviors.nodes.motion.leg_action_state import LegActionState
from behaviors.nodes.motion.mimic_action_definition import MimicActionDefinition
from behaviors.nodes.motion.mimic_action_state import MimicActionState
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.nodes.motion.neck_action_state import NeckActionState
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.nodes.motion.pelvis_action_state import PelvisActionState
from behaviors.nodes.motion.screw_primitive_action_definition import ScrewPrimitiveActionDefinition
from behaviors.nodes.motion.screw_primitive_action_state import ScrewPrimitiveActionState
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition
from behaviors.nodes.motion.spine_action_state import SpineActionState
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.nodes.motion.wait_action_state import WaitActionState
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState
from behaviors.nodes.scene.ai2r_node_definition import AI2RNodeDefinition
from behaviors.nodes.scene.ai2r_node_state import AI2RNodeState
from behaviors.nodes.scene.building_exploration_definition import BuildingExplorationDefinition
from behaviors.nodes.scene.building_exploration_state import BuildingExplorationState
from behaviors.nodes.scene.door_traversal_definition import DoorTraversalDefinition
from behaviors.nodes.scene.door_traversal_state import DoorTraversalState
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition
from behaviors.nodes.scene.scene_action_state import SceneActionState
from behaviors.registry.node_type import NodeType

NODE_TYPES: tuple[NodeType, ...] = (
    NodeType(ActionSequenceDefinition.json_type, 1, ActionSequenceDefinition, ActionSequenceState),
    NodeType(FallbackNodeDefinition.json_type, 2, FallbackNodeDefinition, FallbackNodeState),
    NodeType(ConditionNodeDefinition.json_type, 3, ConditionNodeDefinition, ConditionNodeState),
    NodeType(GotoNodeDefinition.json_type, 4, GotoNodeDefinition, GotoNodeState),
    NodeType(CheckpointNodeDefinition.json_type, 5, CheckpointNodeDefinition, CheckpointNodeState),
    NodeType(SceneActionDefinition.json_type, 6, SceneActionDefinition, SceneActionState),
    NodeType(AI2RNodeDefinition.json_type, 7, AI2RNodeDefinition, AI2RNodeState),
    NodeType(DoorTraversalDefinition.json_type, 8, DoorTraversalDefinition, DoorTraversalState),
    NodeType(
        BuildingExplorationDefinition.json_type,
        9,
        BuildingExplorationDefinition,
        BuildingExplorationState,
    ),
    NodeType(WalkActionDefinition.json_type, 10, WalkActionDefinition, WalkActionState),
    NodeType(ArmActionDefinition.json_type, 11, ArmActionDefinition, ArmActionState),
    NodeType(
        ScrewPrimitiveActionDefinition.json_type,
        12,
        ScrewPrimitiveActionDefinition,
        ScrewPrimitiveActionState,
    ),
    NodeType(NeckActionDefinition.json_type, 13, NeckActionDefinition, NeckActionState),
    NodeType(SpineActionDefinition.json_type, 14, SpineActionDefinition, SpineActionState),
    NodeType(PelvisActionDefinition.json_type, 15, PelvisActionDefinition, PelvisActionState),
    NodeType(LegActionDefinition.json_type, 16, LegActionDefinition, LegActionState),
    NodeType(
        AbilityHandActionDefinition.json_type,
        17,
        AbilityHandActionDefinition,
        AbilityHandActionState,
    ),
    NodeType(
        EZGripperActionDefinition.json_type, 18, EZGripperActionDefinition, EZGripperActionState
    ),
    NodeType(WaitActionDefinition.json_type, 19, WaitActionDefinition, WaitActionState),
    NodeType(MimicActionDefinition.json_type, 20, MimicActionDefinition, MimicActionState),
)
"""Every node type. Type bytes are part of the wire format: append, never renumber."""

_BY_JSON_TYPE = {row.json_type: row for row in NODE_TYPES}
_BY_TYPE_BYTE = {row.type_byte: row for row in NODE_TYPES}


def node_types() -> Iterator[NodeType]:
    """Every registered node type, in registry order."""
    return iter(NODE_TYPES)


def by_json_type(json_type: str) -> NodeType:
    """The row of a JSON type name; the error suggests the closest registered name."""
    row = _BY_JSON_TYPE.get(json_type)
    if row is None:
        raise BehaviorDefinitionError(unknown_type_message(json_type))
    return row


def by_type_byte(type_byte: int) -> NodeType:
    """The row of a wire type byte."""
    row = _BY_TYPE_BYTE.get(type_byte)
    if row is None:
        raise BehaviorDefinitionError(
            f"unknown node type byte {type_byte}; known: 1..{len(NODE_TYPES)} (a newer peer?)"
        )
    return row


def unknown_type_message(json_type: str) -> str:
    """The error text for an unknown type: the closest registered name, or all of them."""
    close = difflib.get_close_matches(json_type, _BY_JSON_TYPE, n=1, cutoff=0.5)
    if close:
        return f"unknown node type '{json_type}'; did you mean '{close[0]}'?"
    return f"unknown node type '{json_type}'; known: {', '.join(_BY_JSON_TYPE)}"
