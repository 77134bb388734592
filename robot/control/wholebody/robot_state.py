"""The estimated robot state the controller runs on, checked and in pinocchio's layout."""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.control.wholebody.controller_errors import ControllerError
from robot.model.robot_description import RobotDescription

FloatArray = npt.NDArray[np.float64]


class RobotState(NamedTuple):
    """One ROBOT_STATE, for pinocchio.

    Attributes:
        utime: the estimate's utime [us].
        q: configuration: pelvis position, quaternion (x y z w), joints [m, -, rad].
        v: velocity: pelvis linear and angular in the pelvis frame, joints [m/s, rad/s].
        contacts: foot switch per side.
    """

    utime: int
    q: FloatArray
    v: FloatArray
    contacts: dict[str, bool]

    @property
    def time_s(self) -> float:
        """Robot time [s]."""
        return self.utime * 1e-6


def robot_state_from_message(message: Any, description: RobotDescription) -> RobotState:
    """Checks a decoded ``robot_state_estimate_t`` and lays it out for pinocchio.

    Raises:
        ControllerError: joints missing or unknown, arrays of the wrong length, a value that is
            not finite or an orientation that is not a unit quaternion.
    """
    names = list(message.joint_names)
    count = int(message.num_joints)
    if not (len(names) == count == len(message.position) == len(message.velocity)):
        raise ControllerError(
            f"robot state joint arrays disagree: num_joints {count}, {len(names)} names, "
            f"{len(message.position)} positions, {len(message.velocity)} velocities"
        )
    if tuple(names) != description.joint_names:
        missing = sorted(set(description.joint_names) - set(names))
        unknown = sorted(set(names) - set(description.joint_names))
        raise ControllerError(
            "robot state joints differ from the model's "
            f"(missing: {', '.join(missing) or 'none'}; unknown: {', '.join(unknown) or 'none'}); "
            "the estimator must publish every joint in model order"
        )
    pose, twist = message.pelvis_pose, message.pelvis_twist
    o = pose.orientation
    wxyz = (o.w, o.x, o.y, o.z)
    values = [
        *wxyz,
        pose.position.x,
        pose.position.y,
        pose.position.z,
        twist.linear.x,
        twist.linear.y,
        twist.linear.z,
        twist.angular.x,
        twist.angular.y,
        twist.angular.z,
    ]
    positions = np.asarray(message.position, dtype=float)
    velocities = np.asarray(message.velocity, dtype=float)
    fields = (
        "pelvis orientation w",
        "pelvis orientation x",
        "pelvis orientation y",
        "pelvis orientation z",
        "pelvis position x",
        "pelvis position y",
        "pelvis position z",
        "pelvis linear velocity x",
        "pelvis linear velocity y",
        "pelvis linear velocity z",
        "pelvis angular velocity x",
        "pelvis angular velocity y",
        "pelvis angular velocity z",
    )
    bad = [name for name, x in zip(fields, values) if not math.isfinite(x)]
    bad += [f"position of {names[i]}" for i in np.flatnonzero(~np.isfinite(positions))]
    bad += [f"velocity of {names[i]}" for i in np.flatnonzero(~np.isfinite(velocities))]
    if bad:
        raise ControllerError(f"robot state is not finite in: {', '.join(bad)}")
    norm = math.sqrt(sum(x * x for x in wxyz))
    if abs(norm - 1.0) > 1e-3:
        raise ControllerError(f"robot state pelvis orientation is not a unit quaternion ({norm})")
    quaternion = pin.Quaternion(o.w / norm, o.x / norm, o.y / norm, o.z / norm)
    q = np.concatenate([values[4:7], quaternion.coeffs(), positions])
    v = np.concatenate([values[7:13], velocities])
    contacts = {
        "LEFT": bool(message.left_foot_in_contact),
        "RIGHT": bool(message.right_foot_in_contact),
    }
    return RobotState(int(message.utime), q, v, contacts)
