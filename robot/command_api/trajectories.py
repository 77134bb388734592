"""Time-parameterized joint and pose trajectories of the accepted commands, and their queues."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Generic, Protocol, TypeVar

import numpy as np
import numpy.typing as npt
import pinocchio as pin

FloatArray = npt.NDArray[np.float64]
T = TypeVar("T")
T_co = TypeVar("T_co", covariant=True)

# the peak speed of a minimum-jerk segment is this multiple of its mean speed
MINIMUM_JERK_PEAK_SPEED_RATIO = 1.875


def minimum_jerk(fraction: float) -> float:
    """The minimum-jerk profile 10s^3 - 15s^4 + 6s^5, with the fraction clipped to 0..1."""
    s = min(max(fraction, 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


class Trajectory(Protocol[T_co]):
    """Something that gives a value at a robot time, fixed before its start and after its end."""

    @property
    def start_time_s(self) -> float: ...

    @property
    def end_time_s(self) -> float: ...

    def sample(self, now_s: float) -> T_co: ...

    def final(self) -> T_co: ...


def _segment(times_s: Sequence[float], start_time_s: float, now_s: float) -> tuple[int, float]:
    # index of the waypoint the current segment ends at, and the fraction done of that segment
    elapsed_s = now_s - start_time_s
    previous_s = 0.0
    for index, time_s in enumerate(times_s):
        if elapsed_s < time_s:
            span_s = time_s - previous_s
            return index, 1.0 if span_s <= 0.0 else (elapsed_s - previous_s) / span_s
        previous_s = time_s
    return len(times_s) - 1, 1.0


@dataclass(frozen=True)
class JointTrajectory:
    """Minimum-jerk segments in joint space from a start through waypoints, stopping at each.

    Attributes:
        start_time_s: robot time of the start [s].
        start_positions: positions at the start [rad, m].
        times_s: waypoint times from the start, non-decreasing [s].
        positions: one row per waypoint [rad, m].
    """

    start_time_s: float
    start_positions: FloatArray
    times_s: tuple[float, ...]
    positions: FloatArray

    @property
    def end_time_s(self) -> float:
        """Robot time of the last waypoint [s]."""
        return self.start_time_s + (self.times_s[-1] if self.times_s else 0.0)

    def sample(self, now_s: float) -> FloatArray:
        """Positions at a robot time [rad, m]."""
        if not self.times_s:
            return self.start_positions.copy()
        index, fraction = _segment(self.times_s, self.start_time_s, now_s)
        before = self.start_positions if index == 0 else self.positions[index - 1]
        after = self.positions[index]
        return np.asarray(before + minimum_jerk(fraction) * (after - before), dtype=float)

    def final(self) -> FloatArray:
        """Positions at the end [rad, m]."""
        return (self.positions[-1] if self.times_s else self.start_positions).copy()


def interpolate_pose(start: pin.SE3, end: pin.SE3, fraction: float) -> pin.SE3:
    """Straight-line position and shortest-arc rotation between two poses."""
    translation = start.translation + fraction * (end.translation - start.translation)
    rotation = start.rotation @ pin.exp3(fraction * pin.log3(start.rotation.T @ end.rotation))
    return pin.SE3(rotation, translation)


@dataclass(frozen=True)
class PoseTrajectory:
    """Minimum-jerk segments in SE(3) (position and rotation) through waypoints.

    Attributes:
        start_time_s: robot time of the start [s].
        start_pose: pose at the start.
        times_s: waypoint times from the start, non-decreasing [s].
        poses: one pose per waypoint.
        apex_heights_m: per waypoint, how far above the higher end the segment's middle rises
            (a swing foot's arc); empty for straight segments [m].
    """

    start_time_s: float
    start_pose: pin.SE3
    times_s: tuple[float, ...]
    poses: tuple[pin.SE3, ...]
    apex_heights_m: tuple[float, ...] = ()

    @property
    def end_time_s(self) -> float:
        """Robot time of the last waypoint [s]."""
        return self.start_time_s + (self.times_s[-1] if self.times_s else 0.0)

    def sample(self, now_s: float) -> pin.SE3:
        """The pose at a robot time."""
        if not self.times_s:
            return pin.SE3(self.start_pose)
        index, fraction = _segment(self.times_s, self.start_time_s, now_s)
        before = self.start_pose if index == 0 else self.poses[index - 1]
        after = self.poses[index]
        s = minimum_jerk(fraction)
        pose = interpolate_pose(before, after, s)
        if self.apex_heights_m:
            z_before, z_after = before.translation[2], after.translation[2]
            rise_m = (
                max(z_before, z_after) + self.apex_heights_m[index] - 0.5 * (z_before + z_after)
            )
            # a parabola in the profile that peaks mid-segment and vanishes at both ends
            pose.translation[2] += 4.0 * s * (1.0 - s) * rise_m
        return pose

    def final(self) -> pin.SE3:
        """The pose at the end."""
        return pin.SE3(self.poses[-1] if self.poses else self.start_pose)


@dataclass
class Segment(Generic[T]):
    """One accepted command on one body-part task.

    Attributes:
        command_id: the command's id, echoed in the task status.
        trajectory: what it plays.
        kind: task_tracking_t KIND_* it is reported as.
        target: what the report compares against (joint array, world pose, height), or None to
            report the trajectory's final value.
        control_frame: for hand poses, the controlled frame in the palm frame.
        joint_indices: for joint trajectories, the description indices of the joints it drives.
    """

    command_id: int
    trajectory: Trajectory[T]
    kind: int
    target: object = None
    control_frame: pin.SE3 | None = None
    joint_indices: tuple[int, ...] = ()


@dataclass
class TrajectoryQueue(Generic[T]):
    """The commands of one task: the one playing first, queued ones after it.

    Attributes:
        segments: not yet finished, in playing order.
        last: the most recently finished one (what the task reports once idle).
    """

    segments: list[Segment[T]] = field(default_factory=list)
    last: Segment[T] | None = None

    def tail(self) -> Segment[T] | None:
        """The last segment queued, else the last finished; None when never commanded."""
        return self.segments[-1] if self.segments else self.last

    def queue_start_s(self, now_s: float) -> float:
        """Where a QUEUE command starts: after the queued ones, or now."""
        return max(now_s, self.segments[-1].trajectory.end_time_s) if self.segments else now_s

    def override(self, segment: Segment[T]) -> None:
        """Drops everything not finished and plays ``segment``."""
        self.segments = [segment]

    def queue(self, segment: Segment[T]) -> None:
        """Plays ``segment`` after the others."""
        self.segments.append(segment)

    def clear(self) -> None:
        """Stops at the current value, remembering the segment being played as finished."""
        if self.segments:
            self.last = self.segments[0]
        self.segments = []

    def advance(self, now_s: float) -> T | None:
        """The value to apply now; None when nothing plays (the state then holds).

        A segment that ends between two calls has its final value applied once, so that a
        trajectory always ends exactly on its last waypoint.
        """
        value: T | None = None
        while self.segments and self.segments[0].trajectory.end_time_s <= now_s:
            self.last = self.segments.pop(0)
            value = self.last.trajectory.final()
        if self.segments and self.segments[0].trajectory.start_time_s <= now_s:
            value = self.segments[0].trajectory.sample(now_s)
        return value

    def current(self) -> Segment[T] | None:
        """The segment to report: the one playing, else the last finished."""
        return self.segments[0] if self.segments else self.last
