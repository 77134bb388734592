"""Executor of the CheckpointNode node type."""

from __future__ import annotations

from behaviors.nodes.control.checkpoint_node_state import CheckpointNodeState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext


class CheckpointNodeExecutor(ActionExecutor[CheckpointNodeState]):
    """A checkpoint is a landmark: it completes as soon as it starts."""

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        return ActionOutcome.SUCCEEDED
