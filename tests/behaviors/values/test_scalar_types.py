"""Tests of the scalar value types: numbers, integers, booleans, text and choices."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from behaviors.io import json_style
from behaviors.nodes.base.common_values import ANGLE, DURATION, LENGTH
from behaviors.values.scalar_types import Boolean, Choice, Integer, Number, Text
from behaviors.values.value_error import InvalidValueError


@pytest.mark.parametrize("raw", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers_are_rejected_with_a_message_naming_the_problem(raw: float) -> None:
    with pytest.raises(InvalidValueError, match="finite.*NaN and infinity are not allowed"):
        LENGTH.from_json(raw)


def test_a_boolean_is_not_a_number() -> None:
    with pytest.raises(InvalidValueError, match=r"expected a number \[m\], got a boolean True"):
        LENGTH.from_json(True)


@pytest.mark.parametrize("raw, described", [("1.0", "a string '1.0'"), (None, "null"),
                                            ([1.0], "a list"), ({}, "an object")])
def test_a_number_field_describes_what_it_got_instead(raw: object, described: str) -> None:
    with pytest.raises(InvalidValueError, match="got " + described.replace("[", r"\[")):
        LENGTH.from_json(raw)


def test_an_integer_is_accepted_as_a_number_and_held_as_a_float() -> None:
    value = LENGTH.from_json(2)
    assert value == 2.0 and isinstance(value, float)


def test_a_number_below_its_minimum_is_rejected() -> None:
    with pytest.raises(InvalidValueError, match="expected at least 0, got -0.5"):
        DURATION.from_json(-0.5)


def test_metres_are_rounded_to_three_decimals_in_files() -> None:
    assert LENGTH.to_json(0.1349159) == 0.135
    assert json_style.dumps(LENGTH.to_json(0.1349159)) == "0.135\n"


def test_degrees_keep_the_decimals_of_their_type() -> None:
    assert ANGLE.to_json(12.3456) == 12.35
    assert Number("N", decimals=1).to_json(40.04) == 40.0


@pytest.mark.parametrize("value", [-0.0, -0.0001, -1e-12])
def test_negative_zero_is_written_as_zero(value: float) -> None:
    written = LENGTH.to_json(value)
    assert written == 0.0 and math.copysign(1.0, written) == 1.0
    assert json_style.dumps(written) == "0.0\n"


def test_values_stay_exact_in_memory_and_are_rounded_only_when_written() -> None:
    assert LENGTH.validate(0.1349159) == 0.1349159


def test_a_nan_arriving_over_lcm_is_rejected() -> None:
    with pytest.raises(InvalidValueError, match="finite"):
        LENGTH.from_lcm(SimpleNamespace(x=math.nan), "x")


@pytest.mark.parametrize("raw", [True, 1.0, 1.5, "3"])
def test_an_integer_must_be_a_whole_number_not_a_bool_float_or_string(raw: object) -> None:
    with pytest.raises(InvalidValueError, match="expected a whole number"):
        Integer().from_json(raw)


def test_an_integer_below_its_minimum_is_rejected() -> None:
    with pytest.raises(InvalidValueError, match="expected at least 1, got 0"):
        Integer(minimum=1).from_json(0)


@pytest.mark.parametrize("raw", [0, 1, "true", None])
def test_a_boolean_must_be_true_or_false(raw: object) -> None:
    with pytest.raises(InvalidValueError, match="expected true or false"):
        Boolean().from_json(raw)


def test_text_rejects_non_strings() -> None:
    with pytest.raises(InvalidValueError, match="expected a string, got a number 3"):
        Text().from_json(3)


def test_text_keeps_non_ascii_characters() -> None:
    assert Text().from_json("Tür öffnen") == "Tür öffnen"


def test_a_choice_accepts_its_options() -> None:
    assert Choice("LEFT", "RIGHT").from_json("RIGHT") == "RIGHT"


@pytest.mark.parametrize("raw, closest", [("left", "LEFT"), ("RIHGT", "RIGHT"), ("Right", "RIGHT")])
def test_a_choice_suggests_the_closest_option(raw: str, closest: str) -> None:
    with pytest.raises(InvalidValueError, match=f"'{raw}' is not one of LEFT, RIGHT; "
                                                f"did you mean '{closest}'"):
        Choice("LEFT", "RIGHT").from_json(raw)


def test_a_choice_lists_its_options_when_nothing_is_close() -> None:
    with pytest.raises(InvalidValueError, match="is not one of LEFT, RIGHT$"):
        Choice("LEFT", "RIGHT").from_json("xyz")


def test_a_choice_must_be_a_string() -> None:
    with pytest.raises(InvalidValueError, match="expected one of LEFT, RIGHT, got a number 0"):
        Choice("LEFT", "RIGHT").from_json(0)


def test_a_number_too_large_for_a_float_is_rejected_as_invalid() -> None:
    with pytest.raises(InvalidValueError):
        LENGTH.from_json(10**400)


def test_an_integer_beyond_the_int32_wire_range_is_rejected() -> None:
    with pytest.raises(InvalidValueError):
        Integer(minimum=0).from_json(2**31)


def test_numpy_scalars_are_accepted_as_numbers() -> None:
    assert Number("m").validate(np.float32(1.5)) == 1.5
    assert Integer().validate(np.int64(3)) == 3
