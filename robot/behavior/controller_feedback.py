"""The LCM edge that feeds executors: robot state, controller and task status, footstep events."""

from __future__ import annotations

import logging
from collections import Counter
from collections.abc import Callable
from typing import Any

from lcmtypes import (
    channels,
    controller_status_t,
    footstep_status_t,
    robot_state_estimate_t,
    task_status_t,
)
from robot.behavior.execution_context import ExecutionContext

LOG = logging.getLogger(__name__)


class ControllerFeedback:
    """Keeps the newest robot state and controller status and hands them to each tick.

    Args:
        lc: the LCM handle.
        on_state: called with every decoded robot state (e.g. to update the robot frames).
    """

    def __init__(self, lc: Any, on_state: Callable[[Any], None] | None = None) -> None:
        self.on_state = on_state
        self.robot_state: Any = None
        self.controller_status: Any = None
        self.task_status: dict[str, Any] = {}
        self.footstep_events: list[Any] = []
        self.rejected: Counter[str] = Counter()
        lc.subscribe(channels.ROBOT_STATE, self._decoded(robot_state_estimate_t, self._state))
        lc.subscribe(
            channels.CONTROLLER_STATUS, self._decoded(controller_status_t, self._controller)
        )
        lc.subscribe(channels.TASK_STATUS, self._decoded(task_status_t, self._tasks))
        lc.subscribe(
            channels.FOOTSTEP_STATUS, self._decoded(footstep_status_t, self.footstep_events.append)
        )

    def _decoded(self, message_type: Any, handler: Callable[[Any], None]) -> Callable[..., None]:
        def receive(channel: str, data: bytes) -> None:
            try:
                message = message_type.decode(data)
            except ValueError as error:
                self.rejected[channel] += 1
                LOG.warning("dropped a %s message: %s", channel, error)
                return
            handler(message)

        return receive

    def _state(self, message: Any) -> None:
        self.robot_state = message
        if self.on_state is not None:
            self.on_state(message)

    def _controller(self, message: Any) -> None:
        self.controller_status = message

    def _tasks(self, message: Any) -> None:
        self.task_status = {task.task_name: task for task in message.tasks}

    def fill(self, context: ExecutionContext) -> None:
        """Put the newest feedback into a tick's context; footstep events are handed over once."""
        context.robot_state = self.robot_state
        if self.robot_state is not None:
            context.joint_positions = dict(
                zip(self.robot_state.joint_names, self.robot_state.position)
            )
        context.controller_status = self.controller_status
        context.task_status = self.task_status
        context.footstep_events = self.footstep_events[:]
        self.footstep_events.clear()
