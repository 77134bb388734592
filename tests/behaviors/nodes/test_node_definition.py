"""Tests of NodeDefinition: tree walks and the LCM payload of a definition."""

from __future__ import annotations

import pytest

from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.values.value_error import InvalidValueError


def test_walk_is_depth_first_and_leaves_are_only_the_leaves() -> None:
    root, group = ActionSequenceDefinition(name="root"), ActionSequenceDefinition(name="g")
    first, second, third = (WaitActionDefinition(name=n) for n in ("1", "2", "3"))
    group.children.extend([first, second])
    root.children.extend([group, third])
    assert [node.name for node in root.walk()] == ["root", "g", "1", "2", "3"]
    assert [node.name for node in root.leaves()] == ["1", "2", "3"]
    assert list(first.leaves()) == [first]


def test_a_new_definition_has_no_children_and_no_file() -> None:
    definition = ActionSequenceDefinition()
    assert (definition.children, definition.file_reference) == ([], None)


def test_the_payload_has_one_record_per_field_and_no_children() -> None:
    stamper = ModificationStamper(writer_id=3, now_s=2.0)
    wait = WaitActionDefinition(stamper)
    wait.wait_duration = 4.0
    message = wait.to_lcm()
    assert message.modified_length == len(wait.specs) == len(message.modified_numbers)
    assert len(message.modified_timestamps_s) == len(message.modified_writers) == len(wait.specs)
    index = [spec.json_name for spec in wait.specs].index("waitDuration")
    record = LastModified(
        message.modified_numbers[index],
        message.modified_timestamps_s[index],
        message.modified_writers[index],
    )
    assert record == LastModified(1, 2.0, 3)
    assert not hasattr(message, "children")


def test_a_bad_value_in_a_payload_names_the_field() -> None:
    message = WaitActionDefinition().to_lcm()
    message.wait_duration = -2.0
    with pytest.raises(InvalidValueError, match="^waitDuration: expected at least 0"):
        WaitActionDefinition.from_lcm(message)


def test_decoded_definitions_belong_to_the_receiving_replica() -> None:
    stamper = ModificationStamper(writer_id=9)
    copy = WaitActionDefinition.from_lcm(WaitActionDefinition().to_lcm(), stamper)
    copy.notes = "local edit"
    assert copy.fields["notes"].modified.writer_id == 9  # type: ignore[union-attr]
