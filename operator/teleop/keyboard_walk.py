"""Footsteps toward a pressed direction, a few at a time, from where the robot stands (pure)."""

from __future__ import annotations

import math
from typing import NamedTuple

STEP_LENGTH_M = 0.2
SIDE_STEP_M = 0.1
TURN_STEP_DEG = 15.0
STANCE_WIDTH_M = 0.2
STEPS_PER_REQUEST = 2
LEFT, RIGHT = 0, 1


class WalkDirection(NamedTuple):
    """What the held keys ask for, each -1, 0 or 1.

    Attributes:
        forward: forward (+1) or backward (-1).
        left: sideways to the left (+1) or right (-1).
        turn: turn left (+1) or right (-1).
    """

    forward: int = 0
    left: int = 0
    turn: int = 0

    @property
    def idle(self) -> bool:
        """Whether no walking key is held."""
        return self == (0, 0, 0)


class PlannedStep(NamedTuple):
    """A footstep in world: side (LEFT/RIGHT), sole position [m] and yaw [rad]."""

    side: int
    x: float
    y: float
    yaw: float


def plan_steps(
    mid_x: float, mid_y: float, yaw: float, direction: WalkDirection, first_side: int = LEFT
) -> list[PlannedStep]:
    """``STEPS_PER_REQUEST`` footsteps from the mid-feet pose (world, [m], [rad]) toward the keys.

    Each step pair advances the mid-feet pose by one step length forward or sideways and one
    turn increment; the feet stay ``STANCE_WIDTH_M`` apart.
    """
    steps = []
    side = first_side
    for _ in range(STEPS_PER_REQUEST):
        yaw += math.radians(TURN_STEP_DEG) * direction.turn / STEPS_PER_REQUEST
        advance = STEP_LENGTH_M * direction.forward / STEPS_PER_REQUEST
        lateral = SIDE_STEP_M * direction.left / STEPS_PER_REQUEST
        mid_x += advance * math.cos(yaw) - lateral * math.sin(yaw)
        mid_y += advance * math.sin(yaw) + lateral * math.cos(yaw)
        offset = STANCE_WIDTH_M / 2 * (1 if side == LEFT else -1)
        steps.append(
            PlannedStep(side, mid_x - offset * math.sin(yaw), mid_y + offset * math.cos(yaw), yaw)
        )
        side = RIGHT if side == LEFT else LEFT
    return steps


def teleop_refusal(armed: bool, automatic_execution: bool, has_robot_state: bool) -> str:
    """Why keyboard walking is not allowed now; "" when it is."""
    if not armed:
        return "arm keyboard walking first"
    if automatic_execution:
        return "automatic execution is on: turn it off to walk by keyboard"
    if not has_robot_state:
        return "no ROBOT_STATE yet: the robot's position is unknown"
    return ""
