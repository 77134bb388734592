"""Tests of the bounded integral action on task errors."""

from __future__ import annotations

import numpy as np
import pytest

from robot.control.wholebody.integral_feedback import IntegralFeedback


def test_a_steady_error_builds_up_until_the_limit() -> None:
    integral = IntegralFeedback(ki=100.0, limit=5.0)
    error = np.array([0.01, -0.02, 0.0])
    first = integral.update("LEFT", error, 0.002)
    assert np.allclose(first, 100.0 * error * 0.002)
    for _ in range(10000):
        offset = integral.update("LEFT", error, 0.002)
    assert np.allclose(offset, [5.0, -5.0, 0.0])


def test_keys_are_apart_and_reset_forgets_all_but_those_kept() -> None:
    integral = IntegralFeedback(ki=10.0, limit=100.0)
    integral.update("LEFT", np.ones(3), 1.0)
    integral.update("RIGHT", np.ones(3), 1.0)
    integral.reset(keep={"RIGHT"})
    assert np.allclose(integral.update("LEFT", np.zeros(3), 1.0), 0.0)
    assert np.allclose(integral.update("RIGHT", np.zeros(3), 1.0), 10.0)


def test_zero_gain_adds_nothing_and_negative_gains_are_refused() -> None:
    assert np.allclose(IntegralFeedback(0.0, 1.0).update("x", np.ones(3), 1.0), 0.0)
    with pytest.raises(ValueError, match="must not be negative"):
        IntegralFeedback(-1.0, 1.0)
