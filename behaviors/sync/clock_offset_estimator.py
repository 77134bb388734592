"""Offset and rate of a peer's clock from NTP-style ping/pong samples, with hard error bounds."""

from __future__ import annotations

import bisect
import math
from typing import NamedTuple

# Per-sample bounds need a bound on the skew and the skew bound needs per-sample bounds; a
# fixed-point iteration from the prior solves both. Every iterate is a valid interval (it is
# intersected with the previous one), and three iterations are within a fraction of a percent of
# the fixed point because the skew terms are second order.
_SKEW_ITERATIONS = 3


class OffsetEstimate(NamedTuple):
    """The peer clock as seen from one local time.

    Attributes:
        offset_s: peer clock minus local clock [s]; 0.0 before the first sample.
        error_bound_s: hard bound on the error of offset_s [s]; inf before the first sample.
        skew: rate difference s in peer = a + (1 + s) * local [-].
        round_trip_s: delay of the newest sample [s]; inf before the first sample.
    """

    offset_s: float
    error_bound_s: float
    skew: float
    round_trip_s: float


class _Sample(NamedTuple):
    t1: float
    t2: float
    t3: float
    t4: float
    offset_s: float
    delay_s: float
    local_mid_s: float
    peer_processing_s: float


def _local_mid(sample: _Sample) -> float:
    return sample.local_mid_s


class ClockOffsetEstimator:
    """Estimates the offset (peer minus local) and rate of a peer clock from four-stamp samples.

    Model: the peer clock reads R(L) = a + (1 + s) * L at local time L, with |s| <= max_skew and
    a and s constant over the window. A sample's offset is wrong by (1 + s)(d1 - d2) / 2 at its
    local midpoint, d1 and d2 being the one-way delays, so its error is at most
    (1 + |s|)(delay + |s| * p) / 2, p the peer's processing time in local units. The skew comes from
    the minimum-delay samples of the oldest and newest buckets of the window; the estimate is
    extrapolated from the sample with the smallest bound. Every bound is hard (no statistics): it
    holds whatever the delays are, as long as the model holds.

    Args:
        window_s: samples whose local midpoint is older than the newest one's by more than this
            are dropped [s].
        bucket_s: width of the buckets the window is split into for the skew estimate [s].
        max_skew: assumed bound on |s| [-], in [0, 1); it is the skew bound until the window spans
            two buckets.
        resolution_s: resolution of the timestamps (1 us on the LCM wire) [s]; bounds widen by a
            few times it.
    """

    def __init__(
        self,
        window_s: float = 30.0,
        bucket_s: float = 2.0,
        max_skew: float = 0.5,
        resolution_s: float = 1e-6,
    ) -> None:
        if not (math.isfinite(window_s) and window_s > 0.0):
            raise ValueError(f"window_s must be a positive number of seconds, got {window_s!r}")
        if not (math.isfinite(bucket_s) and 0.0 < bucket_s <= window_s):
            raise ValueError(f"bucket_s must be in (0, window_s={window_s}], got {bucket_s!r}")
        if not 0.0 <= max_skew < 1.0:
            raise ValueError(f"max_skew must be in [0, 1), got {max_skew!r}")
        if not (math.isfinite(resolution_s) and resolution_s >= 0.0):
            raise ValueError(f"resolution_s must be a non-negative number, got {resolution_s!r}")
        self._window_s = window_s
        self._bucket_s = bucket_s
        self._max_skew = max_skew
        self._resolution_s = resolution_s
        self.reset()

    def reset(self) -> None:
        """Forgets every sample and the rejected count, as for a new peer."""
        self._samples: list[_Sample] = []  # sorted by local midpoint
        self._rejected = 0
        self._dirty = False
        self._skew = 0.0
        self._skew_bound = self._max_skew
        self._anchor: _Sample | None = None
        self._anchor_bound_s = math.inf

    def add_sample(self, t1: float, t2: float, t3: float, t4: float) -> bool:
        """Adds one ping/pong exchange.

        Args:
            t1: ping sent, local clock [s].
            t2: ping received, peer clock [s].
            t3: pong sent, peer clock [s].
            t4: pong received, local clock [s].

        Returns:
            True if the sample was kept. Malformed samples (non-finite, t4 < t1, t3 < t2, negative
            delay) are counted in `rejected`; a sample already older than the window is dropped
            without counting.
        """
        if not all(math.isfinite(t) for t in (t1, t2, t3, t4)) or t4 < t1 or t3 < t2:
            self._rejected += 1
            return False
        delay_s = (t4 - t1) - (t3 - t2)
        if delay_s < 0.0:
            self._rejected += 1
            return False
        sample = _Sample(
            t1=t1,
            t2=t2,
            t3=t3,
            t4=t4,
            offset_s=((t2 - t1) + (t3 - t4)) / 2.0,
            delay_s=delay_s,
            local_mid_s=(t1 + t4) / 2.0,
            peer_processing_s=t3 - t2,
        )
        if self._samples and sample.local_mid_s < self._samples[-1].local_mid_s - self._window_s:
            return False
        # A delayed pong can arrive after a newer one; keeping the list sorted keeps the window and
        # the buckets right.
        bisect.insort(self._samples, sample, key=_local_mid)
        horizon_s = self._samples[-1].local_mid_s - self._window_s
        del self._samples[: bisect.bisect_left(self._samples, horizon_s, key=_local_mid)]
        self._dirty = True
        return True

    @property
    def rejected(self) -> int:
        """Number of malformed samples rejected."""
        return self._rejected

    @property
    def sample_count(self) -> int:
        """Number of samples in the window."""
        return len(self._samples)

    @property
    def round_trip_s(self) -> float:
        """Delay of the newest sample [s]; inf before the first sample."""
        return self._samples[-1].delay_s if self._samples else math.inf

    @property
    def last_sample_local_s(self) -> float | None:
        """Local time the newest sample's pong arrived (its t4) [s]; None before the first."""
        return self._samples[-1].t4 if self._samples else None

    @property
    def skew(self) -> float:
        """Estimated rate difference s [-]; 0.0 until the window spans two buckets."""
        self._refresh()
        return self._skew

    @property
    def skew_bound(self) -> float:
        """Hard bound on the error of `skew` [-]; max_skew until the window spans two buckets."""
        self._refresh()
        return self._skew_bound

    def estimate(self, t_local: float) -> OffsetEstimate:
        """Offset, its error bound, the skew and the round trip at local time t_local [s]."""
        self._refresh()
        anchor = self._anchor
        if anchor is None:
            return OffsetEstimate(0.0, math.inf, 0.0, math.inf)
        age_s = t_local - anchor.local_mid_s
        return OffsetEstimate(
            offset_s=anchor.offset_s + self._skew * age_s,
            error_bound_s=self._anchor_bound_s + self._skew_bound * abs(age_s),
            skew=self._skew,
            round_trip_s=self._samples[-1].delay_s,
        )

    def offset(self, t_local: float) -> float:
        """Peer clock minus local clock at local time t_local [s]; 0.0 before the first sample."""
        return self.estimate(t_local).offset_s

    def error_bound(self, t_local: float) -> float:
        """Hard bound on the error of offset(t_local) [s]; inf before the first sample."""
        return self.estimate(t_local).error_bound_s

    def to_peer(self, t_local: float) -> float:
        """Local time t_local [s] expressed on the peer clock [s]."""
        return t_local + self.offset(t_local)

    def to_local(self, t_peer: float) -> float:
        """Peer time t_peer [s] expressed on the local clock [s]; inverse of to_peer.

        Raises:
            ValueError: if the samples say the peer clock does not advance (skew <= -1).
        """
        self._refresh()
        anchor = self._anchor
        if anchor is None:
            return t_peer
        rate = 1.0 + self._skew
        if rate <= 0.0:
            raise ValueError(f"peer clock does not advance (skew {self._skew:.3f}); no inverse")
        # Solve t + offset_b + skew * (t - mid_b) = t_peer for t.
        return (t_peer - anchor.offset_s + self._skew * anchor.local_mid_s) / rate

    def _refresh(self) -> None:
        if not self._dirty:
            return
        self._dirty = False
        lo, hi = self._solve_skew()
        self._skew = (lo + hi) / 2.0
        self._skew_bound = (hi - lo) / 2.0
        skew_abs, rate_min = self._skew_limits(lo, hi)
        # The bound grows with delay and processing time only; rank by those without the constants.
        factor = skew_abs / rate_min
        anchor = min(self._samples, key=lambda s: s.delay_s + factor * s.peer_processing_s)
        self._anchor = anchor
        self._anchor_bound_s = self._sample_bound(anchor, lo, hi)

    def _solve_skew(self) -> tuple[float, float]:
        """Interval that holds the skew: the prior, narrowed by the oldest and newest buckets."""
        lo, hi = -self._max_skew, self._max_skew
        ends = self._bucket_ends()
        if ends is None:
            return lo, hi
        first, last = ends
        span_s = last.local_mid_s - first.local_mid_s
        measured = (last.offset_s - first.offset_s) / span_s
        for _ in range(_SKEW_ITERATIONS):
            half_width = (
                self._sample_bound(first, lo, hi) + self._sample_bound(last, lo, hi)
            ) / span_s
            new_lo, new_hi = max(lo, measured - half_width), min(hi, measured + half_width)
            if new_lo > new_hi:
                # The samples contradict |s| <= max_skew: the prior is wrong, trust the data alone.
                return measured - half_width, measured + half_width
            lo, hi = new_lo, new_hi
        return lo, hi

    def _bucket_ends(self) -> tuple[_Sample, _Sample] | None:
        """Minimum-delay samples of the oldest and newest buckets; None with fewer than two."""
        newest_s = self._samples[-1].local_mid_s
        best: dict[int, _Sample] = {}
        # Buckets count back from the newest sample so that each one covers a full bucket_s.
        for sample in self._samples:
            index = int((newest_s - sample.local_mid_s) // self._bucket_s)
            kept = best.get(index)
            if kept is None or sample.delay_s < kept.delay_s:
                best[index] = sample
        if len(best) < 2:
            return None
        return best[max(best)], best[min(best)]

    def _skew_limits(self, lo: float, hi: float) -> tuple[float, float]:
        """Largest |s| and smallest peer rate 1 + s allowed by the skew interval [lo, hi]."""
        # The floor only matters when the data contradict the prior; there is no bound then anyway.
        return max(abs(lo), abs(hi)), max(1.0 + lo, 1.0 - self._max_skew)

    def _sample_bound(self, sample: _Sample, lo: float, hi: float) -> float:
        """Hard bound on the sample's offset error at its local midpoint, given s in [lo, hi]."""
        skew_abs, rate_min = self._skew_limits(lo, hi)
        r = self._resolution_s
        # Each stamp may be off by r: the delay by 4r, the peer's processing by 2r, the offset by
        # 2r and the midpoint by r (worth |s| r of offset).
        processing_s = (sample.peer_processing_s + 2.0 * r) / rate_min
        return (1.0 + skew_abs) * (sample.delay_s + 4.0 * r + skew_abs * processing_s) / 2.0 + (
            2.0 + skew_abs
        ) * r
