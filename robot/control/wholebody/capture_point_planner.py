"""The instantaneous capture point (ICP) reference through a piecewise-linear CMP plan.

With the linear inverted pendulum, the ICP ``xi = c + c_dot / omega`` obeys
``xi_dot = omega (xi - r)`` for the centroidal moment pivot ``r``. For a CMP moving linearly in
a segment, ``xi - r - r_dot / omega`` grows as ``exp(omega t)``, so the ICP at each segment's
start follows from the one at its end; the last CMP is where the ICP comes to rest.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


class CmpSegment(NamedTuple):
    """The CMP moving linearly from ``start_xy`` to ``end_xy`` in ``duration_s``."""

    duration_s: float
    start_xy: FloatArray
    end_xy: FloatArray


class CapturePointReference(NamedTuple):
    """The plan at one instant, on the ground plane [m, m/s]."""

    icp_xy: FloatArray
    icp_velocity_xy: FloatArray
    cmp_xy: FloatArray


class CapturePointPlan:
    """An ICP trajectory that ends at rest over the last segment's end CMP.

    Args:
        start_time_s: robot time of the first segment's start [s].
        segments: the CMP plan in order; durations must be positive.
        omega_per_s: the pendulum's natural frequency sqrt(g / z) [1/s].
    """

    def __init__(
        self, start_time_s: float, segments: Sequence[CmpSegment], omega_per_s: float
    ) -> None:
        if not segments:
            raise ValueError("a capture point plan needs at least one CMP segment")
        if any(not s.duration_s > 0.0 for s in segments):
            raise ValueError("CMP segment durations must be positive")
        self.start_time_s = start_time_s
        self.segments = tuple(segments)
        self.omega_per_s = omega_per_s
        # the ICP at the end of each segment, backwards from rest at the final CMP
        ends: list[FloatArray] = [np.asarray(segments[-1].end_xy, dtype=float)]
        for segment in reversed(self.segments[1:]):
            ends.append(self._icp_at_start(segment, ends[-1]))
        ends.reverse()
        self.segment_end_icps = tuple(ends)
        starts = np.cumsum([0.0, *(s.duration_s for s in self.segments)])
        self.segment_start_times_s = tuple(float(t) for t in starts[:-1] + start_time_s)
        self.end_time_s = float(starts[-1] + start_time_s)

    def _icp_at_start(self, segment: CmpSegment, icp_end: FloatArray) -> FloatArray:
        return self._icp(segment, icp_end, 0.0)

    def _icp(self, segment: CmpSegment, icp_end: FloatArray, elapsed_s: float) -> FloatArray:
        rate = (segment.end_xy - segment.start_xy) / segment.duration_s
        offset = rate / self.omega_per_s
        cmp_xy = segment.start_xy + rate * elapsed_s
        decay = math.exp(self.omega_per_s * (elapsed_s - segment.duration_s))
        return np.asarray(cmp_xy + offset + (icp_end - segment.end_xy - offset) * decay)

    @property
    def initial_icp_xy(self) -> FloatArray:
        """Where the plan wants the ICP at its start [m]."""
        return self._icp_at_start(self.segments[0], self.segment_end_icps[0])

    def reference(self, now_s: float) -> CapturePointReference:
        """The ICP, its velocity and the CMP at a robot time; at rest after the end."""
        if now_s >= self.end_time_s:
            rest = np.asarray(self.segments[-1].end_xy, dtype=float)
            return CapturePointReference(rest.copy(), np.zeros(2), rest.copy())
        index = 0
        while index + 1 < len(self.segments) and now_s >= self.segment_start_times_s[index + 1]:
            index += 1
        segment = self.segments[index]
        elapsed_s = max(now_s - self.segment_start_times_s[index], 0.0)
        icp = self._icp(segment, self.segment_end_icps[index], elapsed_s)
        fraction = elapsed_s / segment.duration_s
        cmp_xy = segment.start_xy + fraction * (segment.end_xy - segment.start_xy)
        velocity = self.omega_per_s * (icp - cmp_xy)
        return CapturePointReference(icp, velocity, np.asarray(cmp_xy, dtype=float))
