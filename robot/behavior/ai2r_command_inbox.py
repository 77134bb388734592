"""The LCM edge of AI2R nodes: decodes goto requests from an external reasoning module."""

from __future__ import annotations

import logging
from typing import Any

import lcmtypes
from lcmtypes import ai2r_command_t, channels
from robot.behavior.execution_context import ExecutionContext

LOG = logging.getLogger(__name__)


class AI2RCommandInbox:
    """Collects ``ai2r_command_t`` from AI2R_COMMAND and hands them to the next tick once.

    A message that does not decode as ``ai2r_command_t`` (truncated, or another type sent on the
    channel) is dropped, counted in ``dropped`` and logged with the count and the reason.

    Args:
        lc: the LCM handle.
    """

    def __init__(self, lc: Any) -> None:
        self.commands: list[Any] = []
        self.dropped = 0
        lc.subscribe(channels.AI2R_COMMAND, self.receive)

    def receive(self, channel: str, data: bytes) -> None:
        """LCM handler: decode one message, or drop it, saying why."""
        try:
            command = lcmtypes.decode(ai2r_command_t, data)
        except lcmtypes.DecodeError as error:
            self.dropped += 1
            LOG.warning(
                "dropped a %s message (%d dropped so far): %s",
                channel,
                self.dropped,
                error,
            )
            return
        self.commands.append(command)

    def fill(self, context: ExecutionContext) -> None:
        """Hand the commands received since the last tick to this tick's context."""
        context.ai2r_commands = self.commands[:]
        self.commands.clear()
