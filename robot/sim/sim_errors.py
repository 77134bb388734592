"""Exceptions of the simulator: refused commands and invalid requests."""

from __future__ import annotations

from behaviors.errors import StackError


class SimulationError(StackError, ValueError):
    """The simulator was asked for something it cannot do."""


class CommandRejectedError(SimulationError):
    """A joint command was refused as a whole; nothing of it was applied."""
