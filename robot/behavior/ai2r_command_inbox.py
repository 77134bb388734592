"""The LCM edge of AI2R nodes: decodes goto requests from an external reasoning module."""

from __future__ import annotations

from typing import Any

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.execution_context import ExecutionContext


class AI2RCommandInbox:
    """Collects ``ai2r_command_t`` from AI2R_COMMAND and hands them to the next tick once.

    A message that does not decode as ``ai2r_command_t`` (truncated, or another type sent on the
    channel) is dropped by the guarded edge, counted by reason and logged; ``dropped`` says how
    many.

    Args:
        lc: the process's guarded edge (or an LCM handle).
    """

    def __init__(self, lc: Any) -> None:
        self.commands: list[Any] = []
        self.edge = GuardedEdge.of(lc)
        self.edge.subscribe(channels.AI2R_COMMAND, self.receive)

    @property
    def dropped(self) -> int:
        """AI2R_COMMAND messages dropped so far."""
        return self.edge.rejections.of(channels.AI2R_COMMAND)

    def receive(self, channel: str, command: Any) -> None:
        """Keep one decoded, checked command for the next tick."""
        self.commands.append(command)

    def fill(self, context: ExecutionContext) -> None:
        """Hand the commands received since the last tick to this tick's context."""
        context.ai2r_commands = self.commands[:]
        self.commands.clear()
