"""State estimation on the robot host: foot switches and the floating-base estimator."""

from __future__ import annotations

from robot.estimation.estimation_errors import EstimationError
from robot.estimation.foot_switch import FootSwitch
from robot.estimation.state_estimator import StateEstimator

__all__ = ["EstimationError", "FootSwitch", "StateEstimator"]
