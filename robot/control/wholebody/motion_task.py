"""Motion tasks of the whole-body QP: desired accelerations of frames and joints, with weights."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

FloatArray = npt.NDArray[np.float64]


class MotionTask(NamedTuple):
    """Rows ``J qdd = desired_acceleration - drift``, each weighted, in the QP objective.

    Attributes:
        name: for status and logs, e.g. ``left_palm``.
        jacobian: k x nv rows.
        desired_acceleration: k desired accelerations of the rows [m/s^2, rad/s^2].
        drift: k values of J-dot v [m/s^2, rad/s^2].
        weights: k non-negative weights [-].
    """

    name: str
    jacobian: FloatArray
    desired_acceleration: FloatArray
    drift: FloatArray
    weights: FloatArray


class JointTask(NamedTuple):
    """Desired accelerations of single joints; each row selects one velocity index.

    Attributes:
        name: e.g. ``left_arm``.
        indices: velocity indices (6 + joint index).
        desired_acceleration: one per index [rad/s^2].
        weights: one per index [-].
    """

    name: str
    indices: npt.NDArray[np.int64]
    desired_acceleration: FloatArray
    weights: FloatArray


class PdGains(NamedTuple):
    """Stiffness and damping of a task's feedback [1/s^2, 1/s]."""

    kp: float
    kd: float


def critically_damped(kp: float, damping_ratio: float = 1.0) -> PdGains:
    """Gains with ``kd = 2 zeta sqrt(kp)``."""
    return PdGains(kp, 2.0 * damping_ratio * float(np.sqrt(kp)))


def pose_feedback(
    desired: pin.SE3,
    actual: pin.SE3,
    velocity: FloatArray,
    linear_gains: PdGains,
    angular_gains: PdGains,
    desired_velocity: FloatArray | None = None,
    feed_forward: FloatArray | None = None,
) -> FloatArray:
    """The spatial acceleration (linear, angular; world axes) driving ``actual`` to ``desired``.

    Args:
        desired: the target pose in world.
        actual: the frame's pose in world.
        velocity: the frame's linear and angular velocity in world axes.
        linear_gains: position feedback.
        angular_gains: orientation feedback.
        desired_velocity: the target's velocity (zero when None).
        feed_forward: the target's acceleration (zero when None).
    """
    velocity_error = -velocity if desired_velocity is None else desired_velocity - velocity
    rotation = actual.rotation
    acceleration = np.empty(6)
    acceleration[:3] = (
        linear_gains.kp * (desired.translation - actual.translation)
        + linear_gains.kd * velocity_error[:3]
    )
    acceleration[3:] = (
        angular_gains.kp * (rotation @ pin.log3(rotation.T @ desired.rotation))
        + angular_gains.kd * velocity_error[3:]
    )
    if feed_forward is not None:
        acceleration += feed_forward
    return acceleration


def orientation_feedback(
    desired: FloatArray,
    actual: FloatArray,
    angular_velocity: FloatArray,
    gains: PdGains,
    desired_angular_velocity: FloatArray | None = None,
) -> FloatArray:
    """The angular acceleration (world axes) turning rotation ``actual`` to ``desired``."""
    velocity_error = (
        -angular_velocity
        if desired_angular_velocity is None
        else desired_angular_velocity - angular_velocity
    )
    error = actual @ pin.log3(actual.T @ desired)
    return np.asarray(gains.kp * error + gains.kd * velocity_error, dtype=float)
