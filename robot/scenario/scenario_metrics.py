"""Ground-truth metrics of a run: pelvis height and the estimator's errors, tick by tick."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

# messages kept for matching the other side of their tick: the estimator is not in lockstep, so
# its estimate of a tick may arrive before or after that tick's ground truth
_KEPT_UNMATCHED = 2000


def _position(pose: Any) -> FloatArray:
    p = pose.position
    return np.array([p.x, p.y, p.z], dtype=float)


def _wxyz(pose: Any) -> FloatArray:
    q = pose.orientation
    values = np.array([q.w, q.x, q.y, q.z], dtype=float)
    return values / np.linalg.norm(values)


def orientation_error_rad(wxyz_a: FloatArray, wxyz_b: FloatArray) -> float:
    """The angle of the rotation between two unit quaternions [rad]."""
    dot = min(1.0, abs(float(np.dot(wxyz_a, wxyz_b))))
    return 2.0 * math.acos(dot)


def _keep(
    unmatched: dict[int, tuple[FloatArray, FloatArray]],
    utime: int,
    pose: tuple[FloatArray, FloatArray],
) -> None:
    unmatched[utime] = pose
    if len(unmatched) > _KEPT_UNMATCHED:
        del unmatched[min(unmatched)]


class ScenarioMetrics:
    """Accumulates decoded ``ground_truth_t`` and ``robot_state_estimate_t`` messages.

    An estimate is compared with the ground truth of the same utime (both come from one sensor
    tick). Drift is the estimator's position error at the last compared tick minus its error at
    the first, as a distance.
    """

    def __init__(self) -> None:
        self.truth_count = 0
        self.estimate_count = 0
        self.compared_count = 0
        self.last_truth_utime: int | None = None
        self.start_pelvis_position_m: FloatArray | None = None
        self.pelvis_height_min_m = math.inf
        self.pelvis_height_max_m = -math.inf
        self.pelvis_displacement_max_m = 0.0
        self.position_error_max_m = 0.0
        self.orientation_error_max_rad = 0.0
        self._first_error_m: FloatArray | None = None
        self._last_error_m: FloatArray | None = None
        self._truths: dict[int, tuple[FloatArray, FloatArray]] = {}
        self._estimates: dict[int, tuple[FloatArray, FloatArray]] = {}

    def add_truth(self, truth: Any) -> None:
        """Takes one ground-truth message."""
        position = _position(truth.pelvis_pose)
        utime = int(truth.utime)
        if self.start_pelvis_position_m is None:
            self.start_pelvis_position_m = position
        self.truth_count += 1
        self.last_truth_utime = utime
        self.pelvis_height_min_m = min(self.pelvis_height_min_m, float(position[2]))
        self.pelvis_height_max_m = max(self.pelvis_height_max_m, float(position[2]))
        displacement = float(np.linalg.norm(position - self.start_pelvis_position_m))
        self.pelvis_displacement_max_m = max(self.pelvis_displacement_max_m, displacement)
        pose = (position, _wxyz(truth.pelvis_pose))
        estimate = self._estimates.pop(utime, None)
        if estimate is None:
            _keep(self._truths, utime, pose)
        else:
            self._compare(estimate, pose)

    def add_estimate(self, estimate: Any) -> None:
        """Takes one estimator message; compared once the ground truth of its tick is here."""
        self.estimate_count += 1
        utime = int(estimate.utime)
        pose = (_position(estimate.pelvis_pose), _wxyz(estimate.pelvis_pose))
        truth = self._truths.pop(utime, None)
        if truth is None:
            _keep(self._estimates, utime, pose)
        else:
            self._compare(pose, truth)

    def _compare(
        self, estimate: tuple[FloatArray, FloatArray], truth: tuple[FloatArray, FloatArray]
    ) -> None:
        self.compared_count += 1
        (position, wxyz), (true_position, true_wxyz) = estimate, truth
        error_m = position - true_position
        if self._first_error_m is None:
            self._first_error_m = error_m
        self._last_error_m = error_m
        self.position_error_max_m = max(self.position_error_max_m, float(np.linalg.norm(error_m)))
        angle = orientation_error_rad(wxyz, true_wxyz)
        self.orientation_error_max_rad = max(self.orientation_error_max_rad, angle)

    @property
    def robot_time_s(self) -> float:
        """Robot time of the newest ground truth [s]; 0 before any."""
        return 0.0 if self.last_truth_utime is None else self.last_truth_utime * 1e-6

    def summary(self) -> dict[str, float]:
        """The metrics by name; errors are NaN when no estimate could be compared."""
        nan = math.nan
        compared = self.compared_count > 0
        drift = nan
        if self._first_error_m is not None and self._last_error_m is not None:
            drift = float(np.linalg.norm(self._last_error_m - self._first_error_m))
        start_height = (
            nan if self.start_pelvis_position_m is None else self.start_pelvis_position_m[2]
        )
        return {
            "robot_time_s": self.robot_time_s,
            "pelvis_height_start_m": float(start_height),
            "pelvis_height_min_m": self.pelvis_height_min_m if self.truth_count else nan,
            "pelvis_height_max_m": self.pelvis_height_max_m if self.truth_count else nan,
            "pelvis_displacement_max_m": self.pelvis_displacement_max_m,
            "estimator_position_error_max_m": self.position_error_max_m if compared else nan,
            "estimator_orientation_error_max_deg": (
                math.degrees(self.orientation_error_max_rad) if compared else nan
            ),
            "estimator_position_drift_m": drift,
            "ground_truth_messages": float(self.truth_count),
            "estimator_messages": float(self.estimate_count),
            "estimates_compared": float(self.compared_count),
        }
