"""The node registry: one row per node type, the table every side keys its parts by."""

from __future__ import annotations

import difflib
from collections.abc import Iterator

from behaviors.errors import BehaviorDefinitionError
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.action_sequence_state import ActionSequenceState
from behaviors.nodes.control.checkpoint_node_state import CheckpointNodeState
from behaviors.nodes.control.condition_node_state import ConditionNodeState
from behaviors.nodes.control.fallback_node_state import FallbackNodeState
from behaviors.nodes.control.goto_node_state import GotoNodeState
from behaviors.nodes.motion.ability_hand_action_state import AbilityHandActionState
from behaviors.nodes.motion.arm_action_state import ArmActionState
from behaviors.nodes.motion.ez_gripper_action_state import EZGripperActionState
from behaviors.nodes.motion.leg_action_state import LegActionState
from behaviors.nodes.motion.mimic_action_state import MimicActionState
from behaviors.nodes.motion.neck_action_state import NeckActionState
from behaviors.nodes.motion.pelvis_action_state import PelvisActionState
from behaviors.nodes.motion.screw_primitive_action_state import ScrewPrimitiveActionState
from behaviors.nodes.motion.spine_action_state import SpineActionState
from behaviors.nodes.motion.wait_action_state import WaitActionState
from behaviors.nodes.motion.walk_action_state import WalkActionState
from behaviors.nodes.scene.ai2r_node_state import AI2RNodeState
from behaviors.nodes.scene.building_exploration_state import BuildingExplorationState
from behaviors.nodes.scene.door_traversal_state import DoorTraversalState
from behaviors.nodes.scene.scene_action_state import SceneActionState
from behaviors.registry.node_type import NodeType

STATE_CLASSES: tuple[type[NodeState], ...] = (
    ActionSequenceState,
    FallbackNodeState,
    ConditionNodeState,
    GotoNodeState,
    CheckpointNodeState,
    SceneActionState,
    AI2RNodeState,
    DoorTraversalState,
    BuildingExplorationState,
    WalkActionState,
    ArmActionState,
    ScrewPrimitiveActionState,
    NeckActionState,
    SpineActionState,
    PelvisActionState,
    LegActionState,
    AbilityHandActionState,
    EZGripperActionState,
    WaitActionState,
    MimicActionState,
)
"""The runtime state of every node type; each names its definition class."""


def _rows(states: tuple[type[NodeState], ...]) -> tuple[NodeType, ...]:
    rows = tuple(
        NodeType(
            s.definition_type.json_type, s.definition_type.wire_type_byte, s.definition_type, s
        )
        for s in states
    )
    for field in ("json_type", "type_byte"):
        seen: dict[object, str] = {}
        for row in rows:
            key = getattr(row, field)
            if key in seen:
                raise BehaviorDefinitionError(
                    f"{row.json_type} and {seen[key]} share the {field} {key!r}; "
                    "give each node type its own"
                )
            seen[key] = row.json_type
    return tuple(sorted(rows, key=lambda row: row.type_byte))


NODE_TYPES: tuple[NodeType, ...] = _rows(STATE_CLASSES)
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
