"""Exceptions of the state estimator: sensor messages it cannot use."""

from __future__ import annotations

from behaviors.errors import StackError


class EstimationError(StackError, ValueError):
    """A sensor message is unusable (wrong joints, not finite, a stale tick); it is dropped."""
