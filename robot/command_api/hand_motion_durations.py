"""How long a dexterous hand or gripper motion takes: the robots' trajectories and what an
executor expects."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from robot.command_api.command_limits import COMMAND_LIMITS, CommandLimits
from robot.command_api.trajectories import MINIMUM_JERK_PEAK_SPEED_RATIO

FloatArray = npt.NDArray[np.float64]

MIN_EXPECTED_DURATION_S = 0.5
"""The least time an executor expects a hand or gripper motion to take, however short its
trajectory: the actuators accelerate and settle, and a stalled hand has time to wiggle [s]."""


def hand_trajectory_duration_s(
    start_rad: FloatArray,
    target_rad: FloatArray,
    velocities_rad_s: FloatArray,
    limits: CommandLimits = COMMAND_LIMITS,
) -> float:
    """The minimum-jerk duration of a position-mode hand command on either robot [s].

    Each finger's peak speed is its commanded velocity, or ``limits.hand_speed_rad_per_s``
    where the command gives none (0); the slowest finger sets the duration.
    """
    velocities = np.abs(np.asarray(velocities_rad_s, dtype=float))
    speeds = np.where(velocities > 0.0, velocities, limits.hand_speed_rad_per_s)
    change_rad = np.abs(np.asarray(target_rad, dtype=float) - np.asarray(start_rad, dtype=float))
    return MINIMUM_JERK_PEAK_SPEED_RATIO * float(np.max(change_rad / speeds))


def gripper_trajectory_duration_s(
    start_slides_m: FloatArray, target_slides_m: FloatArray, limits: CommandLimits = COMMAND_LIMITS
) -> float:
    """The minimum-jerk duration of a gripper command on either robot [s].

    The aperture (both slides) changes at a peak of ``limits.gripper_speed_m_per_s``.
    """
    change_m = np.abs(np.asarray(target_slides_m, dtype=float) - np.asarray(start_slides_m))
    return MINIMUM_JERK_PEAK_SPEED_RATIO * float(
        2.0 * np.max(change_m) / limits.gripper_speed_m_per_s
    )


def expected_duration_s(trajectory_duration_s: float) -> float:
    """What an executor expects a hand or gripper motion of this trajectory to take [s]."""
    return max(MIN_EXPECTED_DURATION_S, trajectory_duration_s)
