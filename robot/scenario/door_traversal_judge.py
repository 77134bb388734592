"""Judges a door traversal by ground truth: through the doorway, far enough, still standing."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

PAST_THE_DOOR_M = 0.5
"""How far past the door plane the pelvis must get [m]."""
STANDING_FOR_S = 1.0
"""How long it must then stand, above the fall height, for the run to end in success [s]."""


def _position(pose: Any) -> np.ndarray:
    p = pose.position
    return np.array([p.x, p.y, p.z], dtype=float)


def _yaw(pose: Any) -> float:
    q = pose.orientation
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class DoorTraversalJudge:
    """Watches ground truth for the door scenario's success: through the door, not around it.

    The door plane is the door frame body's y-z plane; the robot starts on its -x side. The
    pelvis must cross the plane inside the doorway (between the posts), reach
    ``PAST_THE_DOOR_M`` beyond it and stay up (true pelvis above ``min_pelvis_height_m``) for
    ``STANDING_FOR_S``. A pelvis below that height at any time is a fall.

    Args:
        width_m: the doorway's clear width [m].
        min_pelvis_height_m: below this the robot fell [m].
    """

    def __init__(self, width_m: float, min_pelvis_height_m: float) -> None:
        self.half_width_m = width_m / 2.0
        self.min_pelvis_height_m = min_pelvis_height_m
        self.fell = False
        self.crossed_in_doorway: bool | None = None
        self.beyond_m = -math.inf
        self.past_since_s: float | None = None
        self.pelvis_height_min_m = math.inf
        self.robot_time_s = 0.0
        self._side: float | None = None

    def add(self, truth: Any) -> None:
        """One ground-truth message of the door world."""
        self.robot_time_s = truth.utime * 1e-6
        pelvis = _position(truth.pelvis_pose)
        self.pelvis_height_min_m = min(self.pelvis_height_min_m, float(pelvis[2]))
        if pelvis[2] < self.min_pelvis_height_m:
            self.fell = True
        frame = truth.body_poses[list(truth.body_names).index("door_frame")]
        origin, yaw = _position(frame), _yaw(frame)
        normal = np.array([math.cos(yaw), math.sin(yaw)])
        along = np.array([-math.sin(yaw), math.cos(yaw)])
        offset = pelvis[:2] - origin[:2]
        depth_m = float(offset @ normal)
        self.beyond_m = depth_m
        side = 1.0 if depth_m >= 0.0 else -1.0
        if self._side is not None and side != self._side and side > 0.0:
            self.crossed_in_doorway = abs(float(offset @ along)) < self.half_width_m
        self._side = side
        if self.past and not self.fell:
            if self.past_since_s is None:
                self.past_since_s = self.robot_time_s
        else:
            self.past_since_s = None

    @property
    def past(self) -> bool:
        """Whether the pelvis is through the doorway and far enough beyond it now."""
        return bool(self.crossed_in_doorway) and self.beyond_m >= PAST_THE_DOOR_M

    @property
    def succeeded(self) -> bool:
        """Through, far enough and standing long enough, and never fell."""
        return (
            not self.fell
            and self.past_since_s is not None
            and self.robot_time_s - self.past_since_s >= STANDING_FOR_S
        )
