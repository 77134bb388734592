"""Tests of the node registry: the twenty node types, their files, and LCM and JSON round trips."""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import Any

import pytest

from behaviors.errors import BehaviorDefinitionError
from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader, BehaviorLibrary, definition_to_json, json_style
from behaviors.nodes.base.action_node_definition import BEGINNING, ActionNodeDefinition
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState
from behaviors.registry import NODE_TYPES, NodeType, by_json_type, by_type_byte, node_types
from behaviors.values.number_list import NumberList
from behaviors.values.record import Record, RecordList
from behaviors.values.scalar_types import Boolean, Choice, Integer, Number, Text
from behaviors.values.value_error import InvalidValueError
from behaviors.values.value_type import ValueType

JSON_TYPES = [
    "ActionSequenceDefinition", "FallbackNodeDefinition", "ConditionNodeDefinition",
    "GotoNodeDefinition", "CheckpointNodeDefinition", "SceneActionDefinition",
    "AI2RNodeDefinition", "DoorTraversalDefinition", "BuildingExplorationDefinition",
    "WalkActionDefinition", "ArmActionDefinition", "ScrewPrimitiveActionDefinition",
    "NeckActionDefinition", "SpineActionDefinition", "PelvisActionDefinition",
    "LegActionDefinition", "AbilityHandActionDefinition", "EZGripperActionDefinition",
    "WaitActionDefinition", "MimicActionDefinition",
]
ROBOT_ID = 0x5EED_0000_0000_0001
rows = pytest.mark.parametrize("row", NODE_TYPES, ids=lambda row: row.json_type)


def non_default(value_type: ValueType, default: Any) -> Any:
    """A valid value of ``value_type`` that differs from ``default`` (and survives rounding)."""
    if isinstance(value_type, Choice):
        return next(option for option in value_type.options if option != default)
    if isinstance(value_type, Text):
        return f"{default} edited" if default else "edited ünïcode"
    if isinstance(value_type, Boolean):
        return not default
    if isinstance(value_type, Integer):
        return default + 3
    if isinstance(value_type, Number):
        return round(default + 1.25, value_type.decimals)
    if isinstance(value_type, NumberList):
        length = value_type.length if value_type.length is not None else 2
        return tuple(round(1.5 + 0.25 * index, value_type.element.decimals)
                     for index in range(length))
    if isinstance(value_type, Record):
        return value_type.validate({spec.json_name: non_default(spec.value_type, spec.default)
                                    for spec in value_type.fields})
    if isinstance(value_type, RecordList):
        return (non_default(value_type.item, value_type.item.default()), value_type.item.default())
    raise AssertionError(f"no non-default value for {type(value_type).__name__}; extend the helper")


def edited_definition(row: NodeType, stamper: ModificationStamper | None = None) -> NodeDefinition:
    """A definition with every field written to a non-default value, each with its own record."""
    stamper = stamper or ModificationStamper(writer_id=ROBOT_ID, now_s=100.0)
    definition = row.definition_class(stamper)
    for index, spec in enumerate(definition.specs):
        if spec.json_name == "name":
            value: Any = f"{row.stem}.json"  # a file's root is named by its library path
        elif spec.json_name == "executeAfterAction":
            value = BEGINNING
        elif spec.json_name == "nodeToGoto":
            value = definition.name
        else:
            value = non_default(spec.value_type, spec.default)
        for _ in range(1 + index % 3):
            stamper.now_s += 0.5
            setattr(definition, spec.lcm_name, value)
    return definition


def edited_state(row: NodeType) -> NodeState:
    """A robot-side state over an edited definition, every status field non-default."""
    state = row.state_class(edited_definition(row), node_id=2**40 + row.type_byte,
                            role=ReplicaRole.ROBOT)
    for spec in state.specs:
        setattr(state, spec.lcm_name, non_default(spec.value_type, spec.default))
    return state


def records(definition: NodeDefinition) -> dict[str, LastModified]:
    return {name: field.modified for name, field in definition.fields.items()}  # type: ignore


def test_there_are_exactly_twenty_node_types_with_the_design_json_names() -> None:
    assert [row.json_type for row in node_types()] == JSON_TYPES


def test_type_bytes_are_unique_and_fit_the_int8_type_table() -> None:
    type_bytes = [row.type_byte for row in NODE_TYPES]
    assert len(set(type_bytes)) == len(type_bytes)
    assert all(1 <= type_byte <= 127 for type_byte in type_bytes)


@rows
def test_rows_are_found_by_json_type_and_by_type_byte(row: NodeType) -> None:
    assert by_json_type(row.json_type) is row
    assert by_type_byte(row.type_byte) is row


def test_an_unknown_json_type_suggests_the_closest_name() -> None:
    with pytest.raises(BehaviorDefinitionError,
                       match="unknown node type 'WaitActonDefinition'; did you mean "
                             "'WaitActionDefinition'"):
        by_json_type("WaitActonDefinition")


def test_an_unknown_json_type_with_nothing_close_lists_the_names() -> None:
    with pytest.raises(BehaviorDefinitionError, match="known: ActionSequenceDefinition, "):
        by_json_type("Zzz")


def test_an_unknown_type_byte_is_an_error_naming_it() -> None:
    with pytest.raises(BehaviorDefinitionError, match="unknown node type byte 99"):
        by_type_byte(99)


@rows
def test_definition_and_state_live_in_stem_files_in_one_folder(row: NodeType) -> None:
    definition_file = Path(inspect.getfile(row.definition_class))
    state_file = Path(inspect.getfile(row.state_class))
    assert definition_file.name == f"{row.stem}_definition.py"
    assert state_file.name == f"{row.stem}_state.py"
    assert definition_file.parent == state_file.parent


@rows
def test_the_class_json_type_matches_its_row(row: NodeType) -> None:
    assert row.definition_class.json_type == row.json_type
    assert row.state_class.definition_type is row.definition_class


@rows
def test_leaves_are_action_nodes_and_groups_are_not(row: NodeType) -> None:
    assert row.is_leaf == issubclass(row.definition_class, ActionNodeDefinition)
    assert row.is_leaf == issubclass(row.state_class, ActionNodeState)


@rows
def test_lcm_type_names_follow_the_stem(row: NodeType) -> None:
    assert row.definition_class.lcm_type_name() == f"{row.stem}_definition_t"
    assert row.state_class.lcm_type_name() == f"{row.stem}_state_t"


@rows
def test_a_state_docstring_says_the_robot_writes_its_status(row: NodeType) -> None:
    assert "robot" in (row.state_class.__doc__ or "")


@rows
def test_the_value_helper_really_edits_every_field(row: NodeType) -> None:
    state = edited_state(row)
    for holder in (state, state.definition):
        for spec in holder.specs:
            assert holder.fields[spec.json_name].value != spec.default, spec.json_name


@rows
def test_a_definition_round_trips_through_its_lcm_message(row: NodeType) -> None:
    definition = edited_definition(row)
    message = definition.to_lcm()
    decoded = type(message).decode(message.encode())
    copy = row.definition_class.from_lcm(decoded)
    assert type(copy) is row.definition_class
    assert copy.values() == definition.values()
    assert records(copy) == records(definition)
    assert len({record.timestamp_s for record in records(copy).values()}) == len(copy.specs)


@rows
def test_a_state_round_trips_through_its_lcm_message_to_an_operator_mirror(row: NodeType) -> None:
    state = edited_state(row)
    message = state.to_lcm()
    decoded = type(message).decode(message.encode())
    definition = row.definition_class.from_lcm(decoded.definition)
    mirror = row.state_class(definition, decoded.id, role=ReplicaRole.OPERATOR)
    mirror.mirror_lcm(decoded)
    assert mirror.id == state.id
    assert mirror.values() == state.values()
    assert definition.values() == state.definition.values()
    assert records(definition) == records(state.definition)


def _message_types(row: NodeType) -> tuple[Any, Any]:
    definition = row.definition_class()
    return type(definition.to_lcm()), type(row.state_class(definition, 1).to_lcm())


def _structurally_different(row: NodeType) -> NodeType:
    fingerprints = [message._get_packed_fingerprint() for message in _message_types(row)]
    return next(other for other in NODE_TYPES if all(
        message._get_packed_fingerprint() != fingerprint
        for message, fingerprint in zip(_message_types(other), fingerprints)))


@rows
def test_decoding_another_types_bytes_fails(row: NodeType) -> None:
    other = _structurally_different(row)
    other_definition, other_state = _message_types(other)
    definition_message, state_message = _message_types(row)
    with pytest.raises(ValueError, match="Decode error"):
        definition_message.decode(other_definition().encode())
    with pytest.raises(ValueError, match="Decode error"):
        state_message.decode(other.state_class(other.definition_class(), 1).to_lcm().encode())


def test_a_definition_with_the_same_fields_as_another_type_is_refused_by_its_type_byte() -> None:
    reader, writer = "ActionSequenceDefinition", "FallbackNodeDefinition"
    # LCM fingerprints ignore struct names, so these bytes decode; the type byte refuses them
    written = by_json_type(writer).definition_class(name="x").to_lcm().encode()
    reader_row = by_json_type(reader)
    decoded = _message_types(reader_row)[0].decode(written)
    with pytest.raises(InvalidValueError, match=f"payload is a {writer}, not a {reader}"):
        reader_row.definition_class.from_lcm(decoded)


@rows
def test_a_definition_message_with_the_wrong_number_of_records_is_rejected(row: NodeType) -> None:
    message = row.definition_class().to_lcm()
    message.modified_numbers = message.modified_numbers[:-1]
    message.modified_timestamps_s = message.modified_timestamps_s[:-1]
    message.modified_writers = message.modified_writers[:-1]
    message.modified_length -= 1
    with pytest.raises(InvalidValueError, match="modification records"):
        row.definition_class.from_lcm(message)


@rows
def test_a_definition_round_trips_through_json(row: NodeType, tmp_path: Path) -> None:
    definition = edited_definition(row)
    name = f"{row.stem}.json"
    (tmp_path / name).write_text(json_style.dumps(definition_to_json(definition)), "utf-8")
    loaded = BehaviorFileLoader(BehaviorLibrary(tmp_path)).load(name)
    assert type(loaded.root) is row.definition_class
    assert loaded.root.values() == definition.values()
    assert loaded.warnings == []


@rows
def test_a_state_runs_only_its_own_definition_type(row: NodeType) -> None:
    other = NODE_TYPES[row.type_byte % len(NODE_TYPES)]
    with pytest.raises(TypeError, match=f"runs a {row.definition_class.__name__}"):
        row.state_class(other.definition_class(), 1)


def test_every_node_state_message_has_its_own_fingerprint() -> None:
    # lcm-spy and decoders tell types apart by fingerprint alone
    fingerprints = {
        _message_types(row)[1]._get_packed_fingerprint(): row.json_type for row in NODE_TYPES
    }
    assert len(fingerprints) == len(NODE_TYPES)
