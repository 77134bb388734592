"""Executor of the ConditionNode node type."""

from __future__ import annotations

import numpy as np

from behaviors.nodes.control.condition_node_definition import ConditionNodeDefinition
from behaviors.nodes.control.condition_node_state import ConditionNodeState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext


class ConditionNodeExecutor(ActionExecutor[ConditionNodeState]):
    """Evaluates its test once when started and completes with the result at once.

    COUNTER succeeds its first ``counterLimit`` evaluations, then fails (a retry budget);
    PROXIMITY succeeds when frame A's origin is within ``maxDistance`` of frame B's;
    CONTAINMENT when frame A's origin is inside the shape centred on frame B (box of sizes x, y,
    z; sphere of radius; cylinder of radius and height along B's z); SUCCEED and FAIL are
    explicit. An unknown frame name fails the condition with the error in its log; a failed
    PROXIMITY or CONTAINMENT logs where frame A was in frame B, for an operator to judge.
    """

    def __init__(self, state: ConditionNodeState) -> None:
        super().__init__(state)
        self.result = False

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        self.state.count = self.state.count + 1
        self.result = self._evaluate(definition, context)
        self.state.last_result = "SUCCESS" if self.result else "FAILURE"

    def _evaluate(self, definition: ConditionNodeDefinition, context: ExecutionContext) -> bool:
        kind = definition.condition_type
        if kind == "SUCCEED":
            return True
        if kind == "FAIL":
            return False
        if kind == "COUNTER":
            if self.state.count <= definition.counter_limit:
                return True
            self.state.log(
                "ERROR",
                f"counted {self.state.count} of its limit {definition.counter_limit}: the "
                "retries are used up",
                context.now_s,
            )
            return False
        transform_a_to_b = context.frames.transform(
            str(definition.frame_name_a), str(definition.frame_name_b)
        )
        position_in_b = np.asarray(transform_a_to_b.translation, dtype=float)
        inside = self._inside(definition, position_in_b)
        if not inside:
            x, y, z = (float(value) for value in position_in_b)
            self.state.log(
                "INFO",
                f"'{definition.frame_name_a}' at ({x:.3f}, {y:.3f}, {z:.3f}) m in "
                f"'{definition.frame_name_b}': not within the condition's "
                + ("distance" if kind == "PROXIMITY" else str(definition.shape_type).lower()),
                context.now_s,
            )
        return inside

    @staticmethod
    def _inside(definition: ConditionNodeDefinition, position_in_b: np.ndarray) -> bool:
        if definition.condition_type == "PROXIMITY":
            return bool(np.linalg.norm(position_in_b) <= definition.max_distance)
        size = definition.shape_dimensions
        if definition.shape_type == "BOX":
            return bool(np.all(np.abs(position_in_b) <= np.asarray(size) / 2))
        if definition.shape_type == "SPHERE":
            return bool(np.linalg.norm(position_in_b) <= size[0])
        radial_m = float(np.linalg.norm(position_in_b[:2]))
        return bool(radial_m <= size[0] and abs(position_in_b[2]) <= size[1] / 2)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        return ActionOutcome.SUCCEEDED if self.result else ActionOutcome.FAILED
