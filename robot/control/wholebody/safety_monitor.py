"""Decides when the controller must give up balancing and damp: a fall or a stale state."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.control.wholebody.support_polygon import project_into

FloatArray = npt.NDArray[np.float64]


class SafetyMonitor:
    """Fall and staleness checks of one tick; each returns the reason, or "" when all is well.

    Args:
        standing_pelvis_height_m: the pelvis above the soles when standing [m].
        min_height_fraction: below this fraction of it, the robot has fallen [-].
        max_tilt_rad: a pelvis tilted more than this has fallen [rad].
        max_capture_point_outside_m: a capture point this far outside the support polygon
            cannot be recovered by stepping in time [m].
        stale_after_s: a gap between state utimes longer than this is stale [s].
    """

    def __init__(
        self,
        standing_pelvis_height_m: float,
        *,
        min_height_fraction: float = 0.6,
        max_tilt_rad: float = 0.8,
        max_capture_point_outside_m: float = 0.25,
        stale_after_s: float = 0.05,
    ) -> None:
        self.min_height_m = min_height_fraction * standing_pelvis_height_m
        self.max_tilt_rad = max_tilt_rad
        self.max_capture_point_outside_m = max_capture_point_outside_m
        self.stale_after_s = stale_after_s
        self._last_utime: int | None = None

    def stale(self, utime: int) -> str:
        """Why a state of this utime is stale (repeated, older, or after a long gap)."""
        last, self._last_utime = self._last_utime, utime
        if last is None:
            return ""
        if utime <= last:
            return f"stale state: utime {utime} does not follow {last}"
        gap_s = (utime - last) * 1e-6
        if gap_s > self.stale_after_s:
            return (
                f"stale state: {gap_s * 1e3:.0f} ms since the previous one (limit "
                f"{self.stale_after_s * 1e3:.0f} ms)"
            )
        return ""

    def fall(
        self, pelvis: pin.SE3, sole_heights_m: FloatArray, icp_xy: FloatArray, hull: FloatArray
    ) -> str:
        """Why the robot has fallen, from the pelvis and the capture point.

        Args:
            pelvis: the pelvis pose in world.
            sole_heights_m: the soles' heights [m].
            icp_xy: the capture point [m].
            hull: the support polygon, counter-clockwise [m].
        """
        height_m = float(pelvis.translation[2] - np.min(sole_heights_m))
        if height_m < self.min_height_m:
            return f"fall: pelvis {height_m:.2f} m above the feet (limit {self.min_height_m:.2f} m)"
        tilt_rad = math.acos(float(np.clip(pelvis.rotation[2, 2], -1.0, 1.0)))
        if tilt_rad > self.max_tilt_rad:
            return f"fall: pelvis tilted {math.degrees(tilt_rad):.0f} deg"
        outside_m = float(np.linalg.norm(project_into(hull, icp_xy) - icp_xy))
        if outside_m > self.max_capture_point_outside_m:
            return (
                f"fall: capture point {outside_m:.2f} m outside the support polygon "
                f"(limit {self.max_capture_point_outside_m:.2f} m)"
            )
        return ""
