"""The joint-PD stand: holds the standing posture so sim, estimator and camera can be exercised."""

from __future__ import annotations

from robot.control.pd_stand.pd_stand_controller import PdStandController
from robot.control.pd_stand.pd_stand_errors import PdStandError
from robot.control.pd_stand.pd_stand_process import PdStandProcess

__all__ = ["PdStandController", "PdStandError", "PdStandProcess"]
