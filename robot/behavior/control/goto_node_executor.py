"""Executor of the GotoNode node type."""

from __future__ import annotations

from behaviors.nodes.control.goto_node_state import GotoNodeState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext


class GotoNodeExecutor(ActionExecutor[GotoNodeState]):
    """A goto asks the root executor to continue at a node (its first leaf) and completes.

    The root executor fails the goto when no node has that name.
    """

    def trigger(self, context: ExecutionContext) -> None:
        context.jump_to = str(self.state.definition.node_to_goto)  # type: ignore[attr-defined]

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        return ActionOutcome.SUCCEEDED
