"""The momentum-based whole-body controller: balance, capture-point walking and body-part tasks."""

from __future__ import annotations

from robot.control.wholebody.controller_errors import (
    CommandRejectedError,
    ControllerError,
    QpFailedError,
)
from robot.control.wholebody.controller_parameters import ControllerParameters
from robot.control.wholebody.whole_body_controller import WholeBodyController

__all__ = [
    "CommandRejectedError",
    "ControllerError",
    "ControllerParameters",
    "QpFailedError",
    "WholeBodyController",
]
