"""The robot side's table of executors, keyed by JSON type like the node registry."""

from __future__ import annotations

from typing import Any

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.control.action_sequence_executor import ActionSequenceExecutor
from robot.behavior.control.checkpoint_node_executor import CheckpointNodeExecutor
from robot.behavior.control.condition_node_executor import ConditionNodeExecutor
from robot.behavior.control.fallback_node_executor import FallbackNodeExecutor
from robot.behavior.control.goto_node_executor import GotoNodeExecutor
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.ability_hand_action_executor import AbilityHandActionExecutor
from robot.behavior.motion.arm_action_executor import ArmActionExecutor
from robot.behavior.motion.ez_gripper_action_executor import EZGripperActionExecutor
from robot.behavior.motion.leg_action_executor import LegActionExecutor
from robot.behavior.motion.mimic_action_executor import MimicActionExecutor
from robot.behavior.motion.neck_action_executor import NeckActionExecutor
from robot.behavior.motion.pelvis_action_executor import PelvisActionExecutor
from robot.behavior.motion.screw_primitive_action_executor import ScrewPrimitiveActionExecutor
from robot.behavior.motion.spine_action_executor import SpineActionExecutor
from robot.behavior.motion.wait_action_executor import WaitActionExecutor
from robot.behavior.motion.walk_action_executor import WalkActionExecutor
from robot.behavior.node_executor import NodeExecutor
from robot.behavior.scene.ai2r_node_executor import AI2RNodeExecutor
from robot.behavior.scene.building_exploration_executor import BuildingExplorationExecutor
from robot.behavior.scene.door_traversal_executor import DoorTraversalExecutor
from robot.behavior.scene.scene_action_executor import SceneActionExecutor

EXECUTORS: dict[str, type[NodeExecutor[Any]]] = {
    "ActionSequenceDefinition": ActionSequenceExecutor,
    "FallbackNodeDefinition": FallbackNodeExecutor,
    "ConditionNodeDefinition": ConditionNodeExecutor,
    "GotoNodeDefinition": GotoNodeExecutor,
    "CheckpointNodeDefinition": CheckpointNodeExecutor,
    "BuildingExplorationDefinition": BuildingExplorationExecutor,
    "WaitActionDefinition": WaitActionExecutor,
    "SceneActionDefinition": SceneActionExecutor,
    "NeckActionDefinition": NeckActionExecutor,
    "SpineActionDefinition": SpineActionExecutor,
    "PelvisActionDefinition": PelvisActionExecutor,
    "LegActionDefinition": LegActionExecutor,
    "ArmActionDefinition": ArmActionExecutor,
    "AbilityHandActionDefinition": AbilityHandActionExecutor,
    "EZGripperActionDefinition": EZGripperActionExecutor,
    "WalkActionDefinition": WalkActionExecutor,
    "ScrewPrimitiveActionDefinition": ScrewPrimitiveActionExecutor,
    "MimicActionDefinition": MimicActionExecutor,
    "DoorTraversalDefinition": DoorTraversalExecutor,
    "AI2RNodeDefinition": AI2RNodeExecutor,
}
"""Node types whose executor exists; the others are listed by ``missing_executors``."""


class UnbuiltActionExecutor(ActionExecutor[ActionNodeState]):
    """Stands in for a leaf type whose executor is not built: starting it fails, saying so."""

    def trigger(self, context: ExecutionContext) -> None:
        raise NotImplementedError(
            f"no executor for {self.state.definition.json_type} yet; this robot cannot run it"
        )

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        return ActionOutcome.FAILED  # never reached: trigger fails the leaf


def executor_for(state: NodeState) -> NodeExecutor[Any]:
    """A new executor for a node."""
    executor_class = EXECUTORS.get(state.definition.json_type)
    if executor_class is not None:
        return executor_class(state)  # type: ignore[arg-type]
    if isinstance(state, ActionNodeState):
        return UnbuiltActionExecutor(state)
    return NodeExecutor(state)


def missing_executors() -> list[str]:
    """JSON types of the registered node types that have no executor yet."""
    from behaviors.registry.node_registry import NODE_TYPES

    return [row.json_type for row in NODE_TYPES if row.json_type not in EXECUTORS]
