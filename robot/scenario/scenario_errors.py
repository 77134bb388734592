"""Exceptions of the scenario harness."""

from __future__ import annotations

from behaviors.errors import StackError


class ScenarioError(StackError):
    """A scenario could not be set up or run."""


class UnknownScenarioError(ScenarioError, ValueError):
    """No scenario has that name."""


class ScenarioParameterError(ScenarioError, ValueError):
    """A scenario parameter is unknown or its value unusable."""
