"""A pose in its frame, in one line."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any


def pose_summary(pose: Mapping[str, Any], frame_name: str) -> str:
    """``(x, y, z) m, yaw/pitch/roll deg in Frame``."""
    return (
        f"target ({pose['x']:.3f}, {pose['y']:.3f}, {pose['z']:.3f}) m, yaw "
        f"{pose['yawInDegrees']:.1f} pitch {pose['pitchInDegrees']:.1f} roll "
        f"{pose['rollInDegrees']:.1f} deg in {frame_name}"
    )
