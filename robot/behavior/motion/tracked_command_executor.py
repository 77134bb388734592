"""The base of motion leaves that send one command and follow it on one controller task."""

from __future__ import annotations

import abc
from typing import Any

from robot.behavior.action_executor import ActionExecutor, ActionStateT
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import Command
from robot.behavior.motion.trajectory_tracking import DEFAULT_POSITION_TOLERANCE_M, TaskTracker


class TrackedCommandExecutor(ActionExecutor[ActionStateT]):
    """``trigger`` builds a command and ``send``s it; the task's status decides the outcome.

    Stopped while running, it sends ``hold_command``: the body part stays where it is now.

    Attributes:
        message: the command sent, for previews and tests.
        tracker: follows it on its task.
    """

    def __init__(self, state: ActionStateT) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None

    def send(
        self,
        context: ExecutionContext,
        command: Command,
        task_name: str,
        duration_s: float,
        *,
        joint_space: bool,
        position_tolerance_m: float = DEFAULT_POSITION_TOLERANCE_M,
        angular_tolerance_rad: float | None = None,
    ) -> int:
        """Sends a command and follows it on ``task_name``; returns its command id."""
        channel, message = command
        self.message = message
        self.state.nominal_execution_duration = duration_s
        command_id = context.command(channel, message)
        self.tracker = TaskTracker(
            task_name,
            command_id,
            joint_space=joint_space,
            position_tolerance_m=position_tolerance_m,
            angular_tolerance_rad=angular_tolerance_rad,
        )
        return command_id

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        if self.tracker is None:
            raise RuntimeError(f"'{self.state.name}' is running without a command sent")
        return self.tracker.update(self.state, context)

    def cancel(self, context: ExecutionContext) -> None:
        if self.tracker is not None:
            context.command(*self.hold_command(context))

    @abc.abstractmethod
    def hold_command(self, context: ExecutionContext) -> Command:
        """The command that keeps this leaf's body part where the robot is now."""
