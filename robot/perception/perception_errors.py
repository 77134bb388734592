"""Exceptions of perception: bad camera input, unknown detectors, missing model weights."""

from __future__ import annotations

from behaviors.errors import StackError


class PerceptionError(StackError, ValueError):
    """Perception was given something it cannot use, or asked for something it does not have."""


class BadImageError(PerceptionError):
    """A camera image is malformed: wrong size, unknown encoding, NaN depth, mismatched pair."""


class DetectorError(PerceptionError):
    """A detector backend cannot be built or run (e.g. its weights are missing)."""
