"""The LCM edge that feeds executors: robot state, controller and task status, footstep events."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.execution_context import ExecutionContext


class ControllerFeedback:
    """Keeps the newest robot state and controller status and hands them to each tick.

    Messages come through the process's guarded edge, which counts and drops bad ones.

    Args:
        lc: the process's guarded edge (or an LCM handle).
        on_state: called with every decoded robot state (e.g. to update the robot frames).
    """

    def __init__(self, lc: Any, on_state: Callable[[Any], None] | None = None) -> None:
        self.on_state = on_state
        self.robot_state: Any = None
        self.controller_status: Any = None
        self.task_status: dict[str, Any] = {}
        self.footstep_events: list[Any] = []
        edge = GuardedEdge.of(lc)
        edge.subscribe(channels.ROBOT_STATE, self._state, in_order=True)
        # replays of older status (one per robot tick) would show tasks done that are not
        edge.subscribe(channels.CONTROLLER_STATUS, self._controller, in_order=True)
        edge.subscribe(channels.TASK_STATUS, self._tasks, in_order=True)
        edge.subscribe(channels.FOOTSTEP_STATUS, self._footstep)

    def _state(self, channel: str, message: Any) -> None:
        self.robot_state = message
        if self.on_state is not None:
            self.on_state(message)

    def _controller(self, channel: str, message: Any) -> None:
        self.controller_status = message

    def _tasks(self, channel: str, message: Any) -> None:
        self.task_status = {task.task_name: task for task in message.tasks}

    def _footstep(self, channel: str, message: Any) -> None:
        self.footstep_events.append(message)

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
