"""A template for a new leaf executor: copy it next to the node type's other three files."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext


class SkeletonActionExecutor(ActionExecutor[ActionNodeState]):
    """What each lifecycle method is for; an executor overrides the ones it needs.

    - ``__init__``: keep references; no I/O, no commands.
    - ``update``: every tick, executing or not; keep status current; never block.
    - ``can_execute``: whether starting now makes sense (frames exist, the robot is ready).
    - ``trigger``: once per start: resolve frames, plan, set ``nominal_execution_duration``,
      send commands (in ``context.preview``, only compute and show).
    - ``update_while_executing`` (required): every tick while running: compare the robot's
      state with the plan and report RUNNING, SUCCEEDED or FAILED. The base class fails it on
      timeout; there is no default success.
    - ``cancel``: when the running leaf is stopped (deleted, skipped by a goto or a jump):
      undo what ``trigger`` commanded, e.g. hold where it is. The base logs the reason.

    A motion leaf that sends one command and follows it on a controller task starts from
    ``TrackedCommandExecutor`` instead.
    """

    def trigger(self, context: ExecutionContext) -> None:
        self.state.nominal_execution_duration = 1.0

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        done = context.now_s - self.start_s >= self.state.nominal_execution_duration
        return ActionOutcome.SUCCEEDED if done else ActionOutcome.RUNNING

    def cancel(self, context: ExecutionContext) -> None:
        """This template commands nothing, so there is nothing to undo."""
