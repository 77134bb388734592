"""Tests of Record and RecordList: nested objects, defaults, paths of errors, LCM structs."""

from __future__ import annotations

import math
from types import MappingProxyType

import pytest

from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.motion.footstep import FOOTSTEP
from behaviors.values.record import RecordList, lcm_class
from behaviors.values.value_error import InvalidValueError

FOOTSTEPS = RecordList(FOOTSTEP)


def test_missing_keys_take_their_defaults() -> None:
    pose = POSE.from_json({"x": 1.0, "yawInDegrees": 90.0})
    assert dict(pose) == {"x": 1.0, "y": 0.0, "z": 0.0, "yawInDegrees": 90.0,
                          "pitchInDegrees": 0.0, "rollInDegrees": 0.0}


def test_a_record_is_read_only() -> None:
    pose = POSE.default()
    assert isinstance(pose, MappingProxyType)
    with pytest.raises(TypeError):
        pose["x"] = 1.0  # type: ignore[index]


def test_default_with_overrides_validates_the_overrides() -> None:
    assert POSE.default(z=0.9)["z"] == 0.9
    with pytest.raises(InvalidValueError):
        POSE.default(z=math.nan)


def test_an_unknown_key_suggests_the_closest_field() -> None:
    with pytest.raises(InvalidValueError) as raised:
        POSE.from_json({"yawInDegree": 10.0})
    assert raised.value.path == ".yawInDegree"
    assert raised.value.reason == "unknown field 'yawInDegree'; did you mean 'yawInDegrees'?"


def test_an_unknown_key_with_nothing_close_lists_the_fields() -> None:
    with pytest.raises(InvalidValueError, match="unknown field 'q'; known: x, y, z, yawInDegrees"):
        POSE.from_json({"q": 1.0})


def test_a_non_object_is_rejected_with_the_expected_fields() -> None:
    with pytest.raises(InvalidValueError, match="expected an object with x, y, z"):
        POSE.from_json([1.0, 2.0])


def test_an_error_carries_the_json_path_below_the_field() -> None:
    with pytest.raises(InvalidValueError) as raised:
        POSE.from_json({"z": "high"})
    assert raised.value.path == ".z"
    assert str(raised.value).startswith(".z: expected a number [m]")


def test_an_error_in_a_list_of_records_carries_the_index_and_key() -> None:
    with pytest.raises(InvalidValueError) as raised:
        FOOTSTEPS.from_json([{"side": "LEFT"}, {"side": "RIGHT", "y": math.inf}])
    assert raised.value.path == "[1].y"
    assert "finite" in raised.value.reason


def test_a_bad_choice_inside_a_list_of_records_suggests_the_option() -> None:
    with pytest.raises(InvalidValueError) as raised:
        FOOTSTEPS.from_json([{"side": "rigth"}])
    assert raised.value.path == "[0].side"
    assert "did you mean 'RIGHT'" in raised.value.reason


def test_a_list_of_records_must_be_a_list() -> None:
    with pytest.raises(InvalidValueError, match="expected a list of objects with side, x"):
        FOOTSTEPS.from_json({"side": "LEFT"})


def test_a_list_of_records_is_held_as_a_tuple() -> None:
    assert FOOTSTEPS.from_json([]) == ()
    assert isinstance(FOOTSTEPS.from_json([{}]), tuple)


def test_json_puts_every_field_in_declaration_order_and_rounds() -> None:
    written = POSE.to_json(POSE.default(x=0.1349159, yawInDegrees=-0.001))
    assert list(written) == [spec.json_name for spec in POSE.fields]
    assert written["x"] == 0.135
    assert math.copysign(1.0, written["yawInDegrees"]) == 1.0


def test_a_record_round_trips_through_its_lcm_struct() -> None:
    pose = POSE.default(x=1.25, y=-2.0, rollInDegrees=33.3)
    message = POSE.to_message(pose)
    decoded = lcm_class("authored_pose_t").decode(message.encode())
    assert POSE.from_message(decoded) == pose


def test_a_list_of_records_round_trips_through_lcm_fields() -> None:
    steps = FOOTSTEPS.from_json([{"side": "RIGHT", "x": 0.3}, {"y": 0.2}])
    holder = type("Holder", (), {})()
    FOOTSTEPS.to_lcm(holder, "footsteps", steps)
    assert holder.footsteps_length == 2
    assert FOOTSTEPS.from_lcm(holder, "footsteps") == steps


def test_a_bad_value_in_an_lcm_list_of_records_names_its_index() -> None:
    holder = type("Holder", (), {})()
    FOOTSTEPS.to_lcm(holder, "footsteps", FOOTSTEPS.from_json([{}, {}]))
    holder.footsteps[1].x = math.nan
    with pytest.raises(InvalidValueError) as raised:
        FOOTSTEPS.from_lcm(holder, "footsteps")
    assert raised.value.path == "[1].x"
