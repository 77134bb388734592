"""Executor of the WaitAction node type."""

from __future__ import annotations

from behaviors.nodes.motion.wait_action_state import WaitActionState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.execution_context import ExecutionContext


class WaitActionExecutor(ActionExecutor):
    """Waits its duration of robot time, then succeeds."""

    state: WaitActionState

    def trigger(self, context: ExecutionContext) -> None:
        self.state.nominal_execution_duration = self.state.definition.wait_duration  # type: ignore[attr-defined]
