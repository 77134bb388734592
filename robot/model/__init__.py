"""The humanoid model: its MJCF, the description naming its parts, and the worlds around it.

``robot_frames`` is the description's forward kinematics into the named robot frames; the
robot's processes and the operator's twin both use it.
"""

from __future__ import annotations

from robot.model.model_errors import RobotModelError, UnknownNameError
from robot.model.robot_description import (
    ARM_PRESETS_LEFT_RAD,
    FRAMES,
    HUMANOID_MJCF_PATH,
    JOINT_GROUPS,
    FrameSpec,
    RobotDescription,
    load_robot_description,
)

__all__ = [
    "ARM_PRESETS_LEFT_RAD",
    "FRAMES",
    "HUMANOID_MJCF_PATH",
    "JOINT_GROUPS",
    "FrameSpec",
    "RobotDescription",
    "RobotModelError",
    "UnknownNameError",
    "load_robot_description",
]
