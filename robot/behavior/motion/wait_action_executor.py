"""Executor of the WaitAction node type."""

from __future__ import annotations

from behaviors.nodes.motion.wait_action_state import WaitActionState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext


class WaitActionExecutor(ActionExecutor[WaitActionState]):
    """Waits its duration of robot time, then succeeds."""

    def trigger(self, context: ExecutionContext) -> None:
        self.state.nominal_execution_duration = self.state.definition.wait_duration  # type: ignore[attr-defined]

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        if context.now_s - self.start_s >= self.state.nominal_execution_duration:
            return ActionOutcome.SUCCEEDED
        return ActionOutcome.RUNNING
