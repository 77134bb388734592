"""The kinematic robot: the controller's command API on a robot that moves exactly as told."""

from __future__ import annotations

from robot.command_api.command_intake import CommandOutcome
from robot.kinematic.kinematic_robot import (
    QP_SOLVER_NAME,
    TASK_NAMES,
    CommandRejection,
    KinematicRobot,
)

__all__ = [
    "QP_SOLVER_NAME",
    "TASK_NAMES",
    "CommandOutcome",
    "CommandRejection",
    "KinematicRobot",
]
