"""The limits and defaults that decide whether a command is accepted, and how it is filled in."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from robot.command_api.command_errors import CommandLimitsError


@dataclass(frozen=True)
class CommandLimits:
    """What every robot taking the command API accepts, and the defaults of what is left out.

    Both robots build their intake from one of these; the executors that send commands read
    the defaults from ``COMMAND_LIMITS``, so a preview plans what a robot would do.

    Attributes:
        pelvis_reach_lower_m: the pelvis box's lower corner relative to standing over the
            mid-feet frame (x, y, z) [m].
        pelvis_reach_upper_m: its upper corner [m].
        pelvis_max_turn_rad: the most the pelvis may tilt or yaw from the feet [rad].
        palm_reach_m: the farthest a palm waypoint may be from the chest [m].
        chest_max_tilt_rad: the most a chest orientation may tilt from upright [rad].
        foot_max_distance_m: the farthest a lifted foot may go from the support foot [m].
        foot_below_tolerance_m: how far a lifted foot may go below the support foot [m].
        weight_shift_s: before a foot lifts, the weight moves onto the other one this long [s].
        step_max_distance_m: the farthest a footstep may land from the other foot [m].
        step_max_rise_m: the most a footstep may rise or drop from the other foot [m].
        swing_duration_s: the swing of a footstep that gives none (<= 0) [s].
        swing_height_m: the swing apex of a footstep that gives none (<= 0) [m].
        transfer_duration_s: the transfer of a footstep list that gives none (0) [s].
        hand_speed_rad_per_s: a finger's speed when a position command gives none [rad/s].
        gripper_speed_m_per_s: how fast the gripper's aperture changes [m/s].
        upright_fraction: WALKING may resume once the pelvis is this fraction of its standing
            height above the lower sole [-].
    """

    pelvis_reach_lower_m: tuple[float, float, float] = (-0.08, -0.06, -0.25)
    pelvis_reach_upper_m: tuple[float, float, float] = (0.08, 0.06, 0.02)
    pelvis_max_turn_rad: float = 0.4
    palm_reach_m: float = 0.9
    chest_max_tilt_rad: float = 0.5
    foot_max_distance_m: float = 0.5
    foot_below_tolerance_m: float = 0.02
    weight_shift_s: float = 1.0
    step_max_distance_m: float = 0.6
    step_max_rise_m: float = 0.3
    swing_duration_s: float = 0.7
    swing_height_m: float = 0.08
    transfer_duration_s: float = 0.25
    hand_speed_rad_per_s: float = 2.0
    gripper_speed_m_per_s: float = 0.1
    upright_fraction: float = 0.85

    def __post_init__(self) -> None:
        for spec in fields(self):
            value = getattr(self, spec.name)
            values = value if isinstance(value, tuple) else (value,)
            if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
                raise CommandLimitsError(f"command limit {spec.name} is not finite: {value!r}")
        if len(self.pelvis_reach_lower_m) != 3 or len(self.pelvis_reach_upper_m) != 3:
            raise CommandLimitsError("the pelvis reach corners need three values (x, y, z)")
        if any(
            lo > 0.0 or hi < 0.0
            for lo, hi in zip(self.pelvis_reach_lower_m, self.pelvis_reach_upper_m)
        ):
            raise CommandLimitsError(
                "the pelvis reach box must hold standing: lower <= 0 <= upper on every axis"
            )
        positive = (
            "pelvis_max_turn_rad",
            "palm_reach_m",
            "chest_max_tilt_rad",
            "foot_max_distance_m",
            "step_max_distance_m",
            "step_max_rise_m",
            "swing_duration_s",
            "swing_height_m",
            "transfer_duration_s",
            "hand_speed_rad_per_s",
            "gripper_speed_m_per_s",
        )
        for name in positive:
            if getattr(self, name) <= 0.0:
                raise CommandLimitsError(f"command limit {name} must be positive")
        if self.foot_below_tolerance_m < 0.0 or self.weight_shift_s < 0.0:
            raise CommandLimitsError(
                "command limits foot_below_tolerance_m and weight_shift_s must not be negative"
            )
        if not 0.0 < self.upright_fraction <= 1.0:
            raise CommandLimitsError("command limit upright_fraction must be in (0, 1]")


COMMAND_LIMITS = CommandLimits()
"""The limits both robots use unless a test builds them otherwise."""
