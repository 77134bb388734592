"""The base of every leaf's executor: start, run, complete or fail, with a timeout, or stop."""

from __future__ import annotations

import abc
from typing import TypeVar

from behaviors.nodes.base.action_node_state import ActionNodeState
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.node_executor import NodeExecutor

TIMEOUT_FACTOR = 3.0
"""A leaf fails when it runs this many times its nominal duration (plus the grace below)."""
TIMEOUT_GRACE_S = 1.0
"""Added to every leaf's time limit, so that a leaf of nominal duration 0 gets a moment [s]."""

ActionStateT = TypeVar("ActionStateT", bound=ActionNodeState)


class ActionExecutor(NodeExecutor[ActionStateT], abc.ABC):
    """A leaf: ``trigger`` once per start, ``update_while_executing`` every tick while it runs.

    The root executor writes the execution flags; an action sets its nominal duration in
    ``trigger`` and reports its outcome from ``update_while_executing``, which every leaf type
    must define (there is no default way to finish). Elapsed time and the timeout are tracked
    here, so a subclass only says when it is done. A running leaf that is interrupted (its node
    deleted, or skipped by a goto or a jump) gets ``stop``: its log says why and ``cancel``
    undoes what ``trigger`` commanded.

    Args:
        state: the leaf's runtime state.
    """

    def __init__(self, state: ActionStateT) -> None:
        super().__init__(state)
        self.start_s = 0.0

    def can_execute(self, context: ExecutionContext) -> bool:
        """Whether the leaf could start now (e.g. its frames exist)."""
        return True

    def trigger(self, context: ExecutionContext) -> None:
        """Once per start: compute and send what the leaf does (or, in preview, only compute)."""

    @abc.abstractmethod
    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        """Every tick while running: RUNNING, SUCCEEDED or FAILED."""

    def cancel(self, context: ExecutionContext) -> None:
        """Undo what ``trigger`` commanded (stop a walk, hold an arm); nothing by default."""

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

    def stop(self, context: ExecutionContext, reason: str) -> None:
        """Called by the root executor when the running leaf is interrupted.

        Args:
            context: this tick's context (``cancel`` commands through it).
            reason: why, for the node's log (e.g. ``deleted from the tree``).
        """
        self.state.log("WARN", f"stopped: {reason}", context.now_s)
        if not context.preview:
            self.cancel(context)
