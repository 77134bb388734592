"""Exceptions of the joint-PD stand."""

from __future__ import annotations

from behaviors.errors import StackError


class PdStandError(StackError, ValueError):
    """A sensor message or a setting the PD stand cannot use."""
