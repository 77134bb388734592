"""A template for a new leaf executor: copy it next to the node type's other three files."""

from __future__ import annotations

from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext


class SkeletonActionExecutor(ActionExecutor):
    """What each lifecycle method is for; an executor overrides the ones it needs.

    - ``__init__``: keep references; no I/O, no commands.
    - ``update``: every tick, executing or not; keep status current; never block.
    - ``can_execute``: whether starting now makes sense (frames exist, the robot is ready).
    - ``trigger``: once per start: resolve frames, plan, set ``nominal_execution_duration``,
      send commands (in ``context.preview``, only compute and show).
    - ``update_while_executing``: every tick while running: compare the robot's state with the
      plan and report RUNNING, SUCCEEDED or FAILED. The base class fails it on timeout.
    """

    def trigger(self, context: ExecutionContext) -> None:
        self.state.nominal_execution_duration = 1.0

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        return super().update_while_executing(context)
