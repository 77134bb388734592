"""Tests of ClockOffsetEstimator: known values, malformed samples, bounds on a simulated link."""

from __future__ import annotations

import math
import random
from typing import NamedTuple

import pytest

from behaviors.sync.clock_offset_estimator import ClockOffsetEstimator, OffsetEstimate

HOUR_S = 3600.0


class Exchange(NamedTuple):
    t1: float
    t2: float
    t3: float
    t4: float


class SimulatedLink:
    """A deterministic link: local clock L, peer clock R(L) = a + (1 + s) L, asymmetric delays.

    Delays and processing are in local seconds. Outbound delays are 0.5 ms plus an exponential
    (mean 3 ms) capped at 20 ms, return delays uniform in 0.1-2 ms, and either direction now and
    then takes a 200 ms spike; the peer spends 0-1 ms between t2 and t3. Stamps are rounded to
    microseconds, as on the LCM wire.
    """

    def __init__(self, seed: int, offset_s: float, skew: float, start_local_s: float = 100.0):
        self.rng = random.Random(seed)
        self.offset_s = offset_s
        self.skew = skew
        self.start_local_s = start_local_s

    def peer_clock(self, t_local: float) -> float:
        return self.offset_s + (1.0 + self.skew) * t_local

    def true_offset(self, t_local: float) -> float:
        return self.offset_s + self.skew * t_local

    def exchange(self, t1: float) -> Exchange:
        rng = self.rng
        outbound_s = 0.0005 + min(rng.expovariate(1.0 / 0.003), 0.0195)
        return_s = rng.uniform(0.0001, 0.002)
        if rng.random() < 0.02:
            if rng.random() < 0.5:
                outbound_s += 0.2
            else:
                return_s += 0.2
        processing_s = rng.uniform(0.0, 0.001)
        received_s = t1 + outbound_s
        t2 = self.peer_clock(received_s)
        t3 = self.peer_clock(received_s + processing_s)
        t4 = received_s + processing_s + return_s
        return Exchange(*(round(t * 1e6) / 1e6 for t in (t1, t2, t3, t4)))

    def run(self, duration_s: float, period_s: float = 0.2) -> list[Exchange]:
        """Exchanges of pings sent every period_s, in the order their pongs arrive."""
        count = int(duration_s / period_s)
        exchanges = [
            self.exchange(self.start_local_s + k * period_s + self.rng.uniform(0.0, 0.001))
            for k in range(count)
        ]
        return sorted(exchanges, key=lambda e: e.t4)


class Check(NamedTuple):
    elapsed_s: float
    error_s: float
    bound_s: float


def run_and_check(
    link: SimulatedLink, duration_s: float, queries_per_sample: int = 2
) -> list[Check]:
    """Feeds the link's exchanges and queries the estimate after each (at t4 and later)."""
    estimator = ClockOffsetEstimator()
    exchanges = link.run(duration_s)
    checks = []
    for index, exchange in enumerate(exchanges):
        assert estimator.add_sample(*exchange)
        next_t4 = exchanges[index + 1].t4 if index + 1 < len(exchanges) else exchange.t4 + 1.0
        queries = [exchange.t4] + [
            link.rng.uniform(exchange.t4, next_t4 + 0.5) for _ in range(queries_per_sample - 1)
        ]
        for t_local in queries:
            estimate = estimator.estimate(t_local)
            checks.append(
                Check(
                    elapsed_s=t_local - link.start_local_s,
                    error_s=abs(estimate.offset_s - link.true_offset(t_local)),
                    bound_s=estimate.error_bound_s,
                )
            )
    return checks


def symmetric_exchange(
    t1: float, offset_s: float, one_way_s: float, processing_s: float, skew: float = 0.0
) -> Exchange:
    """An exchange with equal one-way delays (local seconds) and R(L) = offset_s + (1 + skew) L."""

    def peer(t_local: float) -> float:
        return offset_s + (1.0 + skew) * t_local

    received_s = t1 + one_way_s
    return Exchange(
        t1, peer(received_s), peer(received_s + processing_s), received_s + processing_s + one_way_s
    )


def test_a_symmetric_link_gives_the_exact_offset_and_round_trip() -> None:
    estimator = ClockOffsetEstimator(resolution_s=0.0)
    exchange = symmetric_exchange(50.0, 3.0 * HOUR_S, one_way_s=0.004, processing_s=0.0005)
    assert estimator.add_sample(*exchange)
    mid_s = (exchange.t1 + exchange.t4) / 2.0
    assert estimator.offset(mid_s) == pytest.approx(3.0 * HOUR_S, abs=1e-9)
    assert estimator.round_trip_s == pytest.approx(0.008, abs=1e-9)
    assert estimator.sample_count == 1
    assert estimator.last_sample_local_s == exchange.t4


def test_one_sample_bounds_the_offset_by_the_delay_and_grows_at_max_skew() -> None:
    estimator = ClockOffsetEstimator(max_skew=0.5, resolution_s=0.0)
    exchange = symmetric_exchange(50.0, -HOUR_S, one_way_s=0.004, processing_s=0.0005)
    estimator.add_sample(*exchange)
    mid_s = (exchange.t1 + exchange.t4) / 2.0
    # (1 + |s|)(delay + |s| p) / 2 with |s| <= 0.5 and p <= (t3 - t2) / (1 - 0.5).
    expected_s = 1.5 * (0.008 + 0.5 * 0.0005 / 0.5) / 2.0
    assert estimator.error_bound(mid_s) == pytest.approx(expected_s)
    assert estimator.error_bound(mid_s + 2.0) == pytest.approx(expected_s + 1.0)
    assert estimator.error_bound(mid_s - 2.0) == pytest.approx(expected_s + 1.0)
    assert estimator.skew == 0.0
    assert estimator.skew_bound == 0.5


def test_noise_free_samples_give_the_skew_and_consistent_conversions() -> None:
    estimator = ClockOffsetEstimator()
    for k in range(50):
        estimator.add_sample(*symmetric_exchange(10.0 + 0.2 * k, 2.0 * HOUR_S, 0.002, 0.0, 0.1))
    assert estimator.skew == pytest.approx(0.1, abs=1e-6)
    assert estimator.skew_bound < 1e-3
    t_local = 25.0
    assert estimator.offset(t_local) == pytest.approx(2.0 * HOUR_S + 0.1 * t_local, abs=1e-6)
    assert estimator.to_peer(t_local) == pytest.approx(2.0 * HOUR_S + 1.1 * t_local, abs=1e-6)
    assert estimator.to_local(estimator.to_peer(t_local)) == pytest.approx(t_local, abs=1e-9)


def test_a_skew_beyond_max_skew_follows_the_data() -> None:
    estimator = ClockOffsetEstimator(max_skew=0.5)
    for k in range(50):
        estimator.add_sample(*symmetric_exchange(10.0 + 0.2 * k, 0.0, 0.002, 0.0, 0.8))
    assert estimator.skew == pytest.approx(0.8, abs=1e-3)


def test_no_samples_means_zero_offset_with_an_infinite_bound() -> None:
    estimator = ClockOffsetEstimator()
    assert estimator.estimate(5.0) == OffsetEstimate(0.0, math.inf, 0.0, math.inf)
    assert estimator.to_peer(5.0) == 5.0
    assert estimator.to_local(5.0) == 5.0
    assert estimator.last_sample_local_s is None
    assert estimator.sample_count == 0


@pytest.mark.parametrize(
    "stamps",
    [
        (math.nan, 1.0, 1.0, 2.0),
        (0.0, math.inf, 1.0, 2.0),
        (0.0, 1.0, 1.0, -math.inf),
        (2.0, 5.0, 5.1, 1.0),  # t4 < t1
        (0.0, 5.0, 4.9, 1.0),  # t3 < t2
        (0.0, 5.0, 6.0, 0.5),  # the peer took longer than the round trip: negative delay
    ],
)
def test_malformed_samples_are_rejected_and_counted(stamps: tuple[float, ...]) -> None:
    estimator = ClockOffsetEstimator()
    assert not estimator.add_sample(*stamps)
    assert estimator.rejected == 1
    assert estimator.sample_count == 0
    assert estimator.error_bound(1.0) == math.inf


def test_the_window_keeps_only_recent_samples_and_drops_stale_ones_uncounted() -> None:
    estimator = ClockOffsetEstimator(window_s=30.0)
    for k in range(200):
        estimator.add_sample(*symmetric_exchange(0.2 * k, 1.0, 0.001, 0.0))
    assert 149 <= estimator.sample_count <= 151
    assert not estimator.add_sample(*symmetric_exchange(1.0, 1.0, 0.001, 0.0))
    assert estimator.rejected == 0


def test_a_late_pong_arriving_out_of_order_is_kept_in_order() -> None:
    estimator = ClockOffsetEstimator()
    newer = symmetric_exchange(10.2, 7.0, 0.001, 0.0)
    older = symmetric_exchange(10.0, 7.0, 0.150, 0.0)
    estimator.add_sample(*newer)
    assert estimator.add_sample(*older)
    assert estimator.last_sample_local_s == newer.t4
    assert estimator.round_trip_s == pytest.approx(0.002)


def test_reset_forgets_everything() -> None:
    estimator = ClockOffsetEstimator()
    estimator.add_sample(*symmetric_exchange(1.0, 1.0, 0.001, 0.0))
    estimator.add_sample(math.nan, 0.0, 0.0, 0.0)
    estimator.reset()
    assert estimator.sample_count == 0
    assert estimator.rejected == 0
    assert estimator.error_bound(1.0) == math.inf


@pytest.mark.parametrize(
    "arguments",
    [
        {"window_s": 0.0},
        {"window_s": math.inf},
        {"bucket_s": 0.0},
        {"bucket_s": 31.0},
        {"max_skew": 1.0},
        {"max_skew": -0.1},
        {"resolution_s": -1e-6},
    ],
)
def test_invalid_settings_are_refused(arguments: dict[str, float]) -> None:
    with pytest.raises(ValueError):
        ClockOffsetEstimator(**arguments)


SEEDS = [1, 2, 3]


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("skew", [-0.5, -0.1, 0.0, 0.1, 0.5])
@pytest.mark.parametrize("offset_s", [3.0 * HOUR_S, -3.0 * HOUR_S])
def test_the_true_offset_lies_within_the_bound_at_every_query(
    seed: int, skew: float, offset_s: float
) -> None:
    link = SimulatedLink(seed, offset_s, skew)
    for check in run_and_check(link, duration_s=40.0):
        assert check.error_s <= check.bound_s, (
            f"seed={seed} skew={skew} offset={offset_s}: error {check.error_s:.6f} s over bound "
            f"{check.bound_s:.6f} s at {check.elapsed_s:.2f} s"
        )


@pytest.mark.parametrize("seed", SEEDS)
def test_the_bound_holds_at_epoch_sized_clock_readings(seed: int) -> None:
    link = SimulatedLink(seed, 3.0 * HOUR_S, 0.1, start_local_s=1.7e9)
    for check in run_and_check(link, duration_s=20.0):
        assert check.error_s <= check.bound_s, (
            f"seed={seed}: error {check.error_s:.6f} s over bound {check.bound_s:.6f} s "
            f"at {check.elapsed_s:.2f} s"
        )


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("skew", [0.01, 0.5])
def test_with_drift_the_bound_stays_small_over_ten_minutes(seed: int, skew: float) -> None:
    link = SimulatedLink(seed, -3.0 * HOUR_S, skew)
    warm_up_s = 10.0
    for check in run_and_check(link, duration_s=600.0, queries_per_sample=1):
        assert check.error_s <= check.bound_s, (
            f"seed={seed} skew={skew}: error {check.error_s:.6f} s over bound "
            f"{check.bound_s:.6f} s at {check.elapsed_s:.2f} s"
        )
        if check.elapsed_s > warm_up_s:
            assert check.bound_s < 0.050, (
                f"seed={seed} skew={skew}: bound {check.bound_s:.6f} s at {check.elapsed_s:.2f} s"
            )
