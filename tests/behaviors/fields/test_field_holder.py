"""Tests of FieldHolder and FieldSpec: declared fields, validated and stamped writes."""

from __future__ import annotations

import pytest

from behaviors.errors import BehaviorDefinitionError
from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.field_spec import snake_case
from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.robot_owned_field import RobotOwnedField
from behaviors.nodes.motion.arm_action_state import ArmActionState
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.values.value_error import InvalidValueError


def test_json_names_become_snake_case_lcm_names() -> None:
    assert snake_case("pitchInDegrees") == "pitch_in_degrees"
    assert snake_case("frameNameA") == "frame_name_a"


def test_fields_are_declared_base_classes_first() -> None:
    names = [spec.json_name for spec in NeckActionDefinition.specs]
    assert names == ["name", "notes", "executeAfterAction", "pitchInDegrees", "yawInDegrees",
                     "trajectoryDuration"]


def test_mixed_in_status_fields_are_collected_too() -> None:
    names = [spec.json_name for spec in ArmActionState.specs]
    assert {"positionError", "orientationError", "jointError", "isActive"} <= set(names)
    assert len(names) == len(set(names))


def test_definition_fields_are_bidirectional_and_status_fields_robot_owned() -> None:
    assert all(isinstance(f, BidirectionalField) for f in NeckActionDefinition().fields.values())
    state = ArmActionState(ArmActionState.definition_type(), 1)
    assert all(isinstance(f, RobotOwnedField) for f in state.fields.values())


def test_a_new_holder_takes_every_default() -> None:
    neck = NeckActionDefinition()
    assert neck.values() == {spec.json_name: spec.default for spec in neck.specs}


def test_constructor_values_are_validated_and_not_stamped() -> None:
    neck = NeckActionDefinition(pitch_in_degrees=10.0)
    assert neck.pitch_in_degrees == 10.0
    assert neck.fields["pitchInDegrees"].modified == LastModified()  # type: ignore[union-attr]


def test_an_unknown_constructor_field_lists_the_known_ones() -> None:
    with pytest.raises(BehaviorDefinitionError, match="no field 'pitch'.*pitch_in_degrees"):
        NeckActionDefinition(pitch=1.0)


def test_an_invalid_constructor_value_names_the_field() -> None:
    with pytest.raises(InvalidValueError, match="^trajectoryDuration: expected at least 0"):
        NeckActionDefinition(trajectory_duration=-1.0)


def test_an_attribute_write_is_stamped_by_the_holder_stamper() -> None:
    stamper = ModificationStamper(writer_id=5, now_s=2.0)
    neck = NeckActionDefinition(stamper)
    neck.yaw_in_degrees = 15.0
    stamper.now_s = 3.0
    neck.yaw_in_degrees = 20.0
    assert neck.fields["yawInDegrees"].modified == LastModified(2, 3.0, 5)  # type: ignore[union-attr]


def test_an_invalid_attribute_write_raises_and_changes_nothing() -> None:
    neck = NeckActionDefinition()
    with pytest.raises(InvalidValueError, match="finite"):
        neck.pitch_in_degrees = float("nan")
    assert neck.pitch_in_degrees == 0.0
    assert neck.fields["pitchInDegrees"].modified == LastModified()  # type: ignore[union-attr]


def test_spec_lookup_by_json_name_raises_key_error_for_unknown_names() -> None:
    assert NeckActionDefinition.spec("yawInDegrees").lcm_name == "yaw_in_degrees"
    with pytest.raises(KeyError):
        NeckActionDefinition.spec("yaw")
