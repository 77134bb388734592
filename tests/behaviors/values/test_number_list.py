"""Tests of NumberList: fixed-length lists of finite numbers with a unit."""

from __future__ import annotations

import math

import pytest

from behaviors.values.number_list import NumberList
from behaviors.values.value_error import InvalidValueError

JOINTS = NumberList("deg", length=3, decimals=2)


def test_a_list_is_held_as_a_tuple_of_floats() -> None:
    value = JOINTS.from_json([1, 2.5, -3])
    assert value == (1.0, 2.5, -3.0)
    assert isinstance(value, tuple) and all(isinstance(item, float) for item in value)


def test_a_tuple_is_accepted_from_code() -> None:
    assert JOINTS.validate((0.0, 0.0, 0.0)) == (0.0, 0.0, 0.0)


def test_the_length_is_enforced() -> None:
    with pytest.raises(InvalidValueError, match="expected 3 numbers, got 2"):
        JOINTS.from_json([1.0, 2.0])


def test_any_length_is_accepted_without_a_fixed_length() -> None:
    assert NumberList("m").from_json([]) == ()
    assert len(NumberList("m").from_json([0.0] * 9)) == 9


def test_a_non_list_is_rejected_naming_the_expected_length_and_unit() -> None:
    with pytest.raises(InvalidValueError, match=r"expected a list of 3 numbers \[deg\]"):
        JOINTS.from_json(1.0)


@pytest.mark.parametrize("bad, reason", [(math.nan, "finite"), (True, "got a boolean"),
                                         ("1", "got a string")])
def test_a_bad_element_is_reported_at_its_index(bad: object, reason: str) -> None:
    with pytest.raises(InvalidValueError) as raised:
        JOINTS.from_json([0.0, bad, 0.0])
    assert raised.value.path == "[1]"
    assert reason in raised.value.reason


def test_json_rounds_every_element_and_writes_negative_zero_as_zero() -> None:
    written = JOINTS.to_json((1.23456, -0.0, -0.001))
    assert written == [1.23, 0.0, 0.0]
    assert all(math.copysign(1.0, item) == 1.0 for item in written[1:])


def test_lcm_fields_carry_the_length_and_the_values() -> None:
    holder = type("Holder", (), {})()
    JOINTS.to_lcm(holder, "angles", (1.0, 2.0, 3.0))
    assert (holder.angles_length, holder.angles) == (3, [1.0, 2.0, 3.0])
    assert JOINTS.from_lcm(holder, "angles") == (1.0, 2.0, 3.0)


def test_a_wrong_length_arriving_over_lcm_is_rejected() -> None:
    holder = type("Holder", (), {"angles": [1.0]})()
    with pytest.raises(InvalidValueError, match="expected 3 numbers, got 1"):
        JOINTS.from_lcm(holder, "angles")
