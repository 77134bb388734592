"""Conversions between pinocchio SE3 and the pose3d_t / quaternion_t / vector3d_t messages."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import pose3d_t, quaternion_t, vector3d_t
from robot.command_api.command_errors import MalformedMessageError

FloatArray = npt.NDArray[np.float64]


def check_finite(what: str, *values: float) -> None:
    """Raises MalformedMessageError when any value is NaN or infinite."""
    for value in values:
        if not math.isfinite(float(value)):
            raise MalformedMessageError(f"{what} is not finite ({value})")


def rotation_from_quaternion(message: quaternion_t, what: str) -> FloatArray:
    """The rotation matrix of a quaternion message, which must be finite and near unit length."""
    check_finite(what, message.w, message.x, message.y, message.z)
    norm = math.sqrt(message.w**2 + message.x**2 + message.y**2 + message.z**2)
    # a sender's rounding is fine; a zero or garbage quaternion is a bug worth refusing
    if abs(norm - 1.0) > 1e-2:
        raise MalformedMessageError(f"{what} is not a unit quaternion (norm {norm:.3g})")
    quaternion = pin.Quaternion(
        message.w / norm, message.x / norm, message.y / norm, message.z / norm
    )
    return np.asarray(quaternion.matrix(), dtype=float)


def se3_from_pose(message: pose3d_t, what: str) -> pin.SE3:
    """The SE3 of a pose message, checked (see ``rotation_from_quaternion``)."""
    position = message.position
    check_finite(f"{what} position", position.x, position.y, position.z)
    rotation = rotation_from_quaternion(message.orientation, f"{what} orientation")
    return pin.SE3(rotation, np.array([position.x, position.y, position.z], dtype=float))


def vector_message(values: FloatArray) -> vector3d_t:
    """A vector3d_t from three numbers."""
    message = vector3d_t()
    message.x, message.y, message.z = (float(v) for v in values)
    return message


def pose_message(pose: pin.SE3) -> pose3d_t:
    """A pose3d_t from an SE3."""
    message = pose3d_t()
    message.position = vector_message(pose.translation)
    quaternion = pin.Quaternion(pose.rotation)
    orientation = quaternion_t()
    orientation.w, orientation.x = float(quaternion.w), float(quaternion.x)
    orientation.y, orientation.z = float(quaternion.y), float(quaternion.z)
    message.orientation = orientation
    return message


def pose_vector(pose: pin.SE3) -> list[float]:
    """x y z qw qx qy qz, the layout of task_tracking_t KIND_POSE."""
    quaternion = pin.Quaternion(pose.rotation)
    return [*(float(v) for v in pose.translation), *_wxyz(quaternion)]


def orientation_vector(rotation: FloatArray) -> list[float]:
    """qw qx qy qz, the layout of task_tracking_t KIND_ORIENTATION."""
    return _wxyz(pin.Quaternion(rotation))


def _wxyz(quaternion: pin.Quaternion) -> list[float]:
    return [float(quaternion.w), float(quaternion.x), float(quaternion.y), float(quaternion.z)]
