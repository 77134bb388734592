"""Where local writes get their writer id and timestamp."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class ModificationStamper:
    """Writer identity and current time of one replica, shared by all of its fields.

    The replica's per-tick wrapper sets ``now_s`` (in the agreed time frame) before local work, so
    field writes are stamped without any field reading a clock.

    Attributes:
        writer_id: 64-bit id of the replica.
        now_s: the current time in the agreed time frame [s].
    """

    writer_id: int = 0
    now_s: float = 0.0


UNREPLICATED = ModificationStamper()
"""Stamper of definitions that belong to no replica (files being validated or formatted)."""
