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
    # 64 s^3 (1-s)^3: zero with zero slope and curvature at both ends, 1 at the middle
    u, du = s * (1.0 - s), 1.0 - 2.0 * s
    return (
        64.0 * u**3,
        192.0 * u * u * du,
        384.0 * u * du * du - 384.0 * u * u,
    )


_PHASES = np.linspace(0.0, 1.0, 4001)


def _rise_for_apex(delta_z_m: float, apex_above_start_m: float) -> float:
    # the bump's height that puts the highest point of minimum jerk plus bump at the apex
    jerk = _PHASES**3 * (10.0 - 15.0 * _PHASES + 6.0 * _PHASES**2)
    bump = 64.0 * (_PHASES * (1.0 - _PHASES)) ** 3
    rise_m = apex_above_start_m - 0.5 * delta_z_m
    for _ in range(20):
        peak_m = float(np.max(delta_z_m * jerk + rise_m * bump))
        if abs(peak_m - apex_above_start_m) < 1e-6:
            break
        rise_m += apex_above_start_m - peak_m
    return rise_m


class SwingTrajectory:
    """A swing parameterized by its phase s in 0..1.

    The horizontal motion and the rotation follow a minimum-jerk profile; the height adds an
    arc, scaled so that the highest point is ``height_m`` above the higher end; its acceleration
    is zero at lift-off and touchdown. Time enters through the phase rate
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
        delta_z_m = float(end.translation[2] - start.translation[2])
        self._rise_m = _rise_for_apex(delta_z_m, max(delta_z_m, 0.0) + height_m)
        # the rotation turns about one axis fixed in the start frame
        self._axis_angle = pin.log3(start.rotation.T @ end.rotation)

    def move_end_xy(self, end_xy: FloatArray) -> None:
        """Puts the touchdown at ``end_xy`` (world, height and rotation kept), mid-swing.

        The sample at every phase moves by the minimum-jerk fraction of the shift, so a shift
        that changes little per tick moves the desired sole little per tick [m].
        """
        self.end.translation = np.array([end_xy[0], end_xy[1], self.end.translation[2]])
        self._delta = self.end.translation - self.start.translation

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
