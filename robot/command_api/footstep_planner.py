"""A footstep planner for flat ground: from the current stance to goal poses of the mid-feet."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin


class PlannedStep(NamedTuple):
    """One footstep: which foot, and its sole pose in world."""

    side: str
    sole_in_world: pin.SE3


def _yaw(transform: pin.SE3) -> float:
    return float(pin.rpy.matrixToRpy(transform.rotation)[2])


def _planar(x_m: float, y_m: float, z_m: float, yaw_rad: float) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw_rad), np.array([x_m, y_m, z_m]))


def _wrap(angle_rad: float) -> float:
    return (angle_rad + math.pi) % (2 * math.pi) - math.pi


def plan_footsteps(
    left_sole_in_world: pin.SE3,
    right_sole_in_world: pin.SE3,
    goals_in_world: list[pin.SE3],
    max_step_length_m: float,
    max_step_yaw_rad: float,
) -> list[PlannedStep]:
    """Steps that carry the mid-feet through each goal pose in turn, feet ending side by side.

    Each segment is split into equal strides no longer than ``max_step_length_m`` and turning
    no more than ``max_step_yaw_rad``; the feet alternate, starting with the foot on the side
    the robot moves or turns toward, at the stance width the robot stands with. Goals keep
    their position and yaw; the ground height is the current soles'.
    """
    if max_step_length_m <= 0 or max_step_yaw_rad <= 0:
        raise ValueError("step length and turn limits must be positive")
    width_m = (
        float(
            np.linalg.norm((left_sole_in_world.translation - right_sole_in_world.translation)[:2])
        )
        or 0.2
    )
    z_m = float(min(left_sole_in_world.translation[2], right_sole_in_world.translation[2]))
    feet = {"LEFT": left_sole_in_world, "RIGHT": right_sole_in_world}
    middle = (left_sole_in_world.translation + right_sole_in_world.translation) / 2
    # the mean on the circle: soles at 179 and -179 deg face 180, not 0
    left_yaw = _yaw(left_sole_in_world)
    yaw = _wrap(left_yaw + _wrap(_yaw(right_sole_in_world) - left_yaw) / 2)
    position = middle[:2].copy()
    steps: list[PlannedStep] = []
    for goal in goals_in_world:
        goal_position = goal.translation[:2]
        goal_yaw = _yaw(goal)
        travel = goal_position - position
        turn = _wrap(goal_yaw - yaw)
        count = max(
            1,
            math.ceil(float(np.linalg.norm(travel)) / max_step_length_m - 1e-9),
            math.ceil(abs(turn) / max_step_yaw_rad - 1e-9),
        )
        lateral = float(-math.sin(yaw) * travel[0] + math.cos(yaw) * travel[1])
        side = "LEFT" if (turn > 1e-6 or (abs(turn) <= 1e-6 and lateral >= 0)) else "RIGHT"
        if steps and steps[-1].side == side:
            side = "RIGHT" if side == "LEFT" else "LEFT"
        for stride in range(1, count + 1):
            fraction = stride / count
            mid_xy = position + fraction * travel
            mid_yaw = yaw + fraction * turn
            offset = (width_m / 2) * (1 if side == "LEFT" else -1)
            sole = _planar(
                mid_xy[0] - math.sin(mid_yaw) * offset,
                mid_xy[1] + math.cos(mid_yaw) * offset,
                z_m,
                mid_yaw,
            )
            steps.append(PlannedStep(side, sole))
            feet[side] = sole
            side = "RIGHT" if side == "LEFT" else "LEFT"
        # square up: the trailing foot beside the leading one at the goal
        offset = (width_m / 2) * (1 if side == "LEFT" else -1)
        end_yaw = yaw + turn
        sole = _planar(
            goal_position[0] - math.sin(end_yaw) * offset,
            goal_position[1] + math.cos(end_yaw) * offset,
            z_m,
            end_yaw,
        )
        if not np.allclose(feet[side].translation, sole.translation, atol=1e-3):
            steps.append(PlannedStep(side, sole))
            feet[side] = sole
        position, yaw = goal_position.copy(), _wrap(end_yaw)
    return steps
