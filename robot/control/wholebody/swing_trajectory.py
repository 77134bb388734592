"""The swing foot's path from lift-off to touchdown: minimum jerk across, an arc up and down."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

FloatArray = npt.NDArray[np.float64]


class SwingSample(NamedTuple):
    """The desired sole at one instant, world axes.

    Attributes:
        pose: the sole pose.
        velocity: linear then angular velocity [m/s, rad/s].
        acceleration: linear then angular acceleration [m/s^2, rad/s^2].
    """

    pose: pin.SE3
    velocity: FloatArray
    acceleration: FloatArray


def _minimum_jerk(s: float) -> tuple[float, float, float]:
    # value and first two derivatives with respect to the phase s
    return (
        s**3 * (10.0 - 15.0 * s + 6.0 * s * s),
        30.0 * s * s * (1.0 - s) ** 2,
        60.0 * s * (1.0 - s) * (1.0 - 2.0 * s),
    )


def _bump(s: float) -> tuple[float, float, float]:
    # 16 s^2 (1-s)^2: zero with zero slope at both ends, 1 at the middle
    return (
        16.0 * s * s * (1.0 - s) ** 2,
        32.0 * s * (1.0 - s) * (1.0 - 2.0 * s),
        32.0 * (1.0 - 6.0 * s + 6.0 * s * s),
    )


class SwingTrajectory:
    """A swing parameterized by its phase s in 0..1.

    The horizontal motion and the rotation follow a minimum-jerk profile; the height adds an
    arc whose apex is ``height_m`` above the higher end. Time enters through the phase rate
    (``1 / duration``), which the controller may raise to finish a swing early.

    Args:
        start: the sole at lift-off, in world.
        end: the sole at touchdown, in world.
        height_m: apex above the higher of the two ends [m].
    """

    def __init__(self, start: pin.SE3, end: pin.SE3, height_m: float) -> None:
        self.start = pin.SE3(start)
        self.end = pin.SE3(end)
        self.height_m = height_m
        self._delta = end.translation - start.translation
        self._rise_m = (
            max(start.translation[2], end.translation[2])
            + height_m
            - 0.5 * (start.translation[2] + end.translation[2])
        )
        # the rotation turns about one axis fixed in the start frame
        self._axis_angle = pin.log3(start.rotation.T @ end.rotation)

    def sample(self, s: float, rate_per_s: float) -> SwingSample:
        """The sole at phase ``s`` moving through the phase at ``rate_per_s`` [1/s]."""
        s = min(max(s, 0.0), 1.0)
        m, dm, ddm = _minimum_jerk(s)
        b, db, ddb = _bump(s)
        up = np.array([0.0, 0.0, self._rise_m])
        position = self.start.translation + m * self._delta + b * up
        rotation = self.start.rotation @ pin.exp3(m * self._axis_angle)
        axis_in_world = self.start.rotation @ self._axis_angle
        rate2 = rate_per_s * rate_per_s
        velocity = np.concatenate([(dm * self._delta + db * up), dm * axis_in_world]) * rate_per_s
        acceleration = np.concatenate([ddm * self._delta + ddb * up, ddm * axis_in_world]) * rate2
        return SwingSample(pin.SE3(rotation, position), velocity, acceleration)
