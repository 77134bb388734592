"""The safety monitor names each reason to damp: stale, low, tilted, capture point outside."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from robot.control.wholebody.safety_monitor import SafetyMonitor

SQUARE = np.array([[-0.1, -0.1], [0.1, -0.1], [0.1, 0.1], [-0.1, 0.1]])
FEET = np.array([0.0, 0.0])


def _pelvis(height_m: float = 0.9, tilt_rad: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.utils.rpyToMatrix(tilt_rad, 0.0, 0.0), np.array([0.0, 0.0, height_m]))


def test_a_state_after_a_long_gap_or_out_of_order_is_stale() -> None:
    monitor = SafetyMonitor(0.9, stale_after_s=0.05)
    assert monitor.stale(1_000_000) == ""
    assert monitor.stale(1_002_000) == ""
    assert monitor.stale(1_002_000).startswith("stale state: utime 1002000 does not follow")
    assert monitor.stale(1_100_000).startswith("stale state: 98 ms since the previous one")


def test_standing_upright_over_the_feet_is_no_fall() -> None:
    monitor = SafetyMonitor(0.9)
    assert monitor.fall(_pelvis(), FEET, np.zeros(2), SQUARE) == ""


def test_each_fall_names_its_reason_and_limit() -> None:
    monitor = SafetyMonitor(0.9, min_height_fraction=0.6, max_tilt_rad=0.8)
    low = monitor.fall(_pelvis(0.5), FEET, np.zeros(2), SQUARE)
    assert low == "fall: pelvis 0.50 m above the feet (limit 0.54 m)"
    assert monitor.fall(_pelvis(tilt_rad=1.0), FEET, np.zeros(2), SQUARE).startswith(
        "fall: pelvis tilted 57 deg"
    )
    outside = monitor.fall(_pelvis(), FEET, np.array([0.5, 0.0]), SQUARE)
    assert outside == "fall: capture point 0.40 m outside the support polygon (limit 0.25 m)"


def test_the_height_counts_from_the_lower_sole() -> None:
    monitor = SafetyMonitor(0.9)
    assert monitor.fall(_pelvis(0.9), np.array([0.0, 0.4]), np.zeros(2), SQUARE) == ""
