"""What an executing leaf reports each tick."""

from __future__ import annotations

import enum


class ActionOutcome(enum.Enum):
    """A leaf is still running, has succeeded, or has failed."""

    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
