"""The real-time deadline monitor: on-time, late and missing commands, each counted once."""

from __future__ import annotations

import math

import pytest

from robot.sim.deadline_monitor import PENDING_TICKS, DeadlineMonitor

PERIOD_S = 0.002


def test_a_command_within_the_period_is_on_time_and_its_latency_is_kept() -> None:
    monitor = DeadlineMonitor(PERIOD_S)
    monitor.published(1000, 10.0)
    monitor.answered(1000, 10.0015)
    monitor.resolve_all(11.0)
    report = monitor.report()
    assert (report.ticks, report.misses) == (1, 0)
    assert report.latencies_s == pytest.approx((0.0015,))


def test_a_late_command_is_a_miss_and_still_in_the_latencies() -> None:
    monitor = DeadlineMonitor(PERIOD_S)
    monitor.published(1000, 10.0)
    monitor.answered(1000, 10.003)
    report = monitor.report()
    assert (report.ticks, report.misses) == (1, 1)
    assert report.latencies_s == pytest.approx((0.003,))


def test_a_tick_never_answered_is_a_miss_once_its_deadline_passes() -> None:
    monitor = DeadlineMonitor(PERIOD_S)
    monitor.published(1000, 10.0)
    monitor.resolve_all(10.001)
    assert monitor.report().ticks == 0  # not yet due
    monitor.published(3000, 10.0021)
    report = monitor.report()
    assert (report.ticks, report.misses) == (1, 1)
    # an answer after the miss adds its latency but no second count
    monitor.answered(1000, 10.004)
    monitor.answered(3000, 10.003)
    report = monitor.report()
    assert (report.ticks, report.misses) == (2, 1)
    assert len(report.latencies_s) == 2


def test_repeated_and_unknown_answers_change_nothing() -> None:
    monitor = DeadlineMonitor(PERIOD_S)
    monitor.published(1000, 10.0)
    monitor.answered(1000, 10.001)
    monitor.answered(1000, 10.0012)
    monitor.answered(777, 10.0012)
    report = monitor.report()
    assert (report.ticks, report.misses, len(report.latencies_s)) == (1, 0, 1)


def test_ticks_beyond_the_pending_window_are_resolved_as_misses() -> None:
    monitor = DeadlineMonitor(PERIOD_S)
    for tick in range(PENDING_TICKS + 5):
        monitor.published(tick, 10.0)  # all at once: none due by time yet
    assert monitor.report().misses == 5


def test_the_miss_rate_and_percentiles() -> None:
    monitor = DeadlineMonitor(PERIOD_S)
    for tick in range(10):
        monitor.published(tick, float(tick))
        if tick != 3:
            monitor.answered(tick, tick + 0.0001 * (tick + 1))
    monitor.resolve_all(100.0)
    report = monitor.report()
    assert report.miss_rate == pytest.approx(0.1)
    assert report.percentile_s(0.0) == pytest.approx(0.0001)
    assert report.percentile_s(1.0) == pytest.approx(0.0010)
    assert math.isnan(DeadlineMonitor(PERIOD_S).report().percentile_s(0.5))


def test_a_deadline_must_be_positive() -> None:
    with pytest.raises(ValueError, match="deadline must be positive"):
        DeadlineMonitor(0.0)
