"""The base of every leaf's executor: start, run, complete or fail, with a timeout."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.node_executor import NodeExecutor

TIMEOUT_FACTOR = 3.0
"""A leaf fails when it runs this many times its nominal duration (plus the grace below)."""
TIMEOUT_GRACE_S = 1.0


class ActionExecutor(NodeExecutor):
    """A leaf: ``trigger`` once per start, ``update_while_executing`` every tick while it runs.

    The root executor writes the execution flags; an action sets its nominal duration in
    ``trigger`` and reports its outcome from ``update_while_executing``. Elapsed time and the
    timeout are tracked here, so a subclass only says when it is done.

    Args:
        state: the leaf's runtime state.
    """

    state: ActionNodeState

    def __init__(self, state: ActionNodeState) -> None:
        super().__init__(state)
        self.start_s = 0.0

    def can_execute(self, context: ExecutionContext) -> bool:
        """Whether the leaf could start now (e.g. its frames exist)."""
        return True

    def trigger(self, context: ExecutionContext) -> None:
        """Once per start: compute and send what the leaf does (or, in preview, only compute)."""

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        """Every tick while running: the outcome so far. By default: done after the duration."""
        elapsed_s = context.now_s - self.start_s
        if elapsed_s >= self.state.nominal_execution_duration:
            return ActionOutcome.SUCCEEDED
        return ActionOutcome.RUNNING

    def start(self, context: ExecutionContext) -> None:
        """Called by the root executor: reset timing, then ``trigger``."""
        self.start_s = context.now_s
        self.state.elapsed_execution_time = 0.0
        self.state.nominal_execution_duration = 0.0
        self.trigger(context)

    def step(self, context: ExecutionContext) -> ActionOutcome:
        """Called by the root executor while running: outcome, elapsed time and the timeout."""
        elapsed_s = max(0.0, context.now_s - self.start_s)
        self.state.elapsed_execution_time = elapsed_s
        outcome = self.update_while_executing(context)
        limit_s = TIMEOUT_FACTOR * self.state.nominal_execution_duration + TIMEOUT_GRACE_S
        if outcome is ActionOutcome.RUNNING and elapsed_s > limit_s:
            self.state.log(
                "ERROR", f"timed out after {elapsed_s:.1f} s (limit {limit_s:.1f} s)", context.now_s
            )
            return ActionOutcome.FAILED
        return outcome
