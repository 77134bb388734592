"""ControllerParameters refuse, when built, a value the controller cannot work with."""

from __future__ import annotations

import dataclasses
import math

import pytest

from robot.control.wholebody.controller_errors import InvalidParameterError
from robot.control.wholebody.controller_parameters import ControllerParameters

NAMES = [spec.name for spec in dataclasses.fields(ControllerParameters)]


def test_the_defaults_are_valid() -> None:
    ControllerParameters()


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0])
def test_a_non_finite_or_negative_value_is_refused_naming_the_field(name: str, bad: float) -> None:
    with pytest.raises(InvalidParameterError, match=f"controller parameter {name} must be"):
        ControllerParameters(**{name: bad})


def test_a_zero_regularization_is_refused() -> None:
    with pytest.raises(InvalidParameterError, match="rho_weight must be above 0"):
        ControllerParameters(rho_weight=0.0)


def test_a_zero_task_weight_switches_the_task_off_and_is_allowed() -> None:
    assert ControllerParameters(palm_angular_weight=0.0).palm_angular_weight == 0.0


def test_a_cmp_gain_of_one_or_less_is_refused() -> None:
    with pytest.raises(InvalidParameterError, match="cmp_feedback_gain must be above 1"):
        ControllerParameters(cmp_feedback_gain=1.0)


def test_a_value_that_is_not_a_number_is_refused() -> None:
    with pytest.raises(InvalidParameterError, match="height_kp must be a number"):
        ControllerParameters(height_kp="50")  # type: ignore[arg-type]
