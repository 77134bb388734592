"""Tests of the virtual foot switch's hysteresis and debounce."""

from __future__ import annotations

import pytest

from robot.estimation.foot_switch import FootSwitch


def test_switch_opens_only_after_the_debounce_below_the_off_threshold() -> None:
    switch = FootSwitch(1000.0, debounce_ticks=3)
    assert [switch.update(50.0) for _ in range(3)] == [True, True, False]


def test_a_load_between_the_thresholds_keeps_either_state() -> None:
    closed = FootSwitch(1000.0, debounce_ticks=1)
    opened = FootSwitch(1000.0, debounce_ticks=1, in_contact=False)
    assert all(closed.update(150.0) for _ in range(10))
    assert not any(opened.update(150.0) for _ in range(10))


def test_a_single_spike_does_not_flip_the_switch() -> None:
    switch = FootSwitch(1000.0, debounce_ticks=3, in_contact=False)
    loads = [500.0, 0.0, 500.0, 500.0, 0.0, 500.0, 500.0, 500.0]
    assert [switch.update(load) for load in loads] == [False] * 7 + [True]


def test_bad_thresholds_and_loads_are_refused() -> None:
    with pytest.raises(ValueError, match="off_fraction < on_fraction"):
        FootSwitch(1000.0, on_fraction=0.1, off_fraction=0.2)
    with pytest.raises(ValueError, match="not finite"):
        FootSwitch(1000.0).update(float("nan"))
