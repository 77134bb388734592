"""CommandLimits refuse, when built, limits that cannot be right, naming the field."""

from __future__ import annotations

import dataclasses
import math

import pytest

from robot.command_api.command_errors import CommandLimitsError
from robot.command_api.command_limits import COMMAND_LIMITS, CommandLimits

SCALARS = [
    spec.name
    for spec in dataclasses.fields(CommandLimits)
    if not isinstance(getattr(COMMAND_LIMITS, spec.name), tuple)
]


@pytest.mark.parametrize("name", SCALARS)
def test_a_non_finite_limit_is_refused_naming_it(name: str) -> None:
    with pytest.raises(CommandLimitsError, match=name):
        CommandLimits(**{name: math.nan})


@pytest.mark.parametrize("name", SCALARS)
def test_a_negative_limit_is_refused_naming_it(name: str) -> None:
    with pytest.raises(CommandLimitsError, match=name):
        CommandLimits(**{name: -1.0})


def test_a_pelvis_box_that_excludes_standing_is_refused() -> None:
    with pytest.raises(CommandLimitsError, match="lower <= 0 <= upper"):
        CommandLimits(pelvis_reach_lower_m=(0.01, -0.06, -0.25))
    with pytest.raises(CommandLimitsError, match="three values"):
        CommandLimits(pelvis_reach_upper_m=(0.1, 0.1))  # type: ignore[arg-type]


def test_an_upright_fraction_above_one_is_refused() -> None:
    with pytest.raises(CommandLimitsError, match="upright_fraction"):
        CommandLimits(upright_fraction=1.5)
