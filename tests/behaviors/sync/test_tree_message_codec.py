"""Tests of tree_message_codec: snapshots through bytes, and every kind of bad message refused."""

from __future__ import annotations

import math
import random
import struct
from collections.abc import Callable
from typing import Any

import pytest

from behaviors.errors import BehaviorDefinitionError
from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from lcmtypes import behavior_tree_t, execution_control_t, heartbeat_t, last_modified_t

ROBOT_ID = 0x5151
OPERATOR_ID = 0x6161


def definition_content(definition: Any) -> dict[str, tuple[Any, Any]]:
    return {
        name: (field.value, field.modified)
        for name, field in definition.fields.items()
        if isinstance(field, BidirectionalField)
    }


def snapshot_content(snapshot: TreeSnapshot) -> dict[str, Any]:
    return {
        "sender": (snapshot.sender_id, snapshot.sender_role, snapshot.update_number),
        "utime": snapshot.utime,
        "root": (snapshot.root_id, snapshot.root_modified),
        "execution": snapshot.execution,
        "requests": (
            snapshot.manual_step_requests,
            snapshot.failure_reset_requests,
            snapshot.stop_requests,
        ),
        "all_headers": snapshot.all_headers,
        "headers": snapshot.headers,
        "tombstones": snapshot.tombstones,
        "payloads": {
            node_id: (
                type(payload.definition),
                definition_content(payload.definition),
                payload.status,
            )
            for node_id, payload in snapshot.payloads.items()
        },
    }


def make_robot() -> TreeReplica:
    """A robot with a varied tree (door traversal: every kind of value) and some status."""
    robot = TreeReplica(ReplicaRole.ROBOT, ROBOT_ID, now_s=50.0)
    robot.replace_root(BehaviorFileLoader().load("door/RightPushDoor.json").root)
    leaf = robot.tree.leaves()[1]
    leaf.is_executing = True
    leaf.log("ERROR", "grip lost", 49.5)
    robot.set_execution("nextExecutionIndex", 2)
    robot.control.manual_step.request()
    robot.control.stop.request()
    robot.control.stop.request()
    leaves = robot.tree.leaves()
    robot.remove(leaves[-1].id)  # a tombstone
    robot.move(leaves[2].id, robot.root_id, 0)  # a location with a previous parent
    return robot


@pytest.fixture(scope="module")
def good() -> tuple[TreeSnapshot, bytes]:
    snapshot = make_robot().publish(123_456)
    return snapshot, codec.encode(snapshot)


def altered(data: bytes, change: Callable[[Any], None]) -> bytes:
    message = behavior_tree_t.decode(data)
    for name in message.__slots__:  # decoded arrays are tuples; make them editable
        if isinstance(getattr(message, name), tuple):
            setattr(message, name, list(getattr(message, name)))
    change(message)
    return message.encode()


def set_item(struct: Any, name: str, index: int, value: Any) -> None:
    """One item of an array of a nested struct (decoded arrays are tuples)."""
    values = list(getattr(struct, name))
    values[index] = value
    setattr(struct, name, values)


def drop_last_record(struct: Any) -> None:
    """A struct's last last-modified record gone, its count one lower."""
    for name in ("modified_numbers", "modified_timestamps_s", "modified_writers"):
        setattr(struct, name, list(getattr(struct, name))[:-1])
    struct.modified_length -= 1


def reason_of(data: bytes) -> str:
    with pytest.raises(SyncMessageError) as caught:
        codec.decode(data)
    assert caught.value.detail
    assert str(caught.value).startswith(caught.value.reason)
    return caught.value.reason


def first_payload(message: Any) -> tuple[str, Any]:
    for name in message.__slots__:
        value = getattr(message, name)
        if isinstance(value, list) and value and hasattr(value[0], "definition"):
            return name, value[0]
    raise AssertionError("no payload in the message")


def test_snapshot_with_payloads_round_trips_through_bytes(good) -> None:
    snapshot, data = good
    assert len(snapshot.payloads) == len(snapshot.headers) == len(list(make_robot().tree))
    assert snapshot.all_headers and len(snapshot.tombstones) == 1

    decoded = codec.decode(data)

    assert snapshot_content(decoded) == snapshot_content(snapshot)
    assert codec.encode(decoded) == data


def test_header_only_snapshot_round_trips() -> None:
    robot = make_robot()
    robot.publish(1)
    idle = robot.publish(2)
    assert idle.payloads == {}

    assert snapshot_content(codec.decode(codec.encode(idle))) == snapshot_content(idle)


def test_empty_operator_snapshot_round_trips() -> None:
    snapshot = TreeReplica(ReplicaRole.OPERATOR, OPERATOR_ID).publish(0)

    decoded = codec.decode(codec.encode(snapshot))

    assert snapshot_content(decoded) == snapshot_content(snapshot)
    assert decoded.root_id == 0 and decoded.headers == []


def test_decoded_snapshot_applies_on_an_operator(good) -> None:
    snapshot, data = good
    operator = TreeReplica(ReplicaRole.OPERATOR, OPERATOR_ID)

    operator.receive(codec.decode(data))
    operator.apply_received(0.0)

    assert [state.id for state in operator.tree] == [header.node_id for header in snapshot.headers]
    assert operator.waiting_for_data == set()
    assert operator.control.next_execution_index == 2


def test_another_lcm_types_bytes_are_refused(good) -> None:
    control = execution_control_t()
    assert reason_of(heartbeat_t().encode()) == "decode"
    assert reason_of(control.encode()) == "decode"
    assert reason_of(last_modified_t().encode()) == "decode"


@pytest.mark.parametrize("keep", [0, 7, 8, 40, 0.5, -1])
def test_truncated_bytes_are_refused(good, keep: float) -> None:
    _, data = good
    cut = int(len(data) * keep) if isinstance(keep, float) else keep
    assert reason_of(data[:cut]) == "decode"


def test_random_garbage_is_refused() -> None:
    rng = random.Random(5)
    for size in (1, 8, 16, 100, 5000):
        assert reason_of(rng.randbytes(size)) == "decode"
    fingerprint = behavior_tree_t._get_packed_fingerprint()
    for _ in range(50):
        assert reason_of(fingerprint + rng.randbytes(rng.randrange(0, 400))) == "decode"


def test_corrupted_bytes_decode_or_raise_sync_message_error_only(good) -> None:
    # whatever a flipped byte does, the codec answers with a snapshot or a SyncMessageError
    _, data = good
    rng = random.Random(11)
    reasons: set[str] = set()
    for _ in range(300):
        corrupted = bytearray(data)
        for _ in range(rng.randint(1, 3)):
            corrupted[rng.randrange(8, len(corrupted))] = rng.randrange(256)
        try:
            codec.decode(bytes(corrupted))
        except SyncMessageError as error:
            reasons.add(error.reason)
    assert "decode" in reasons


PRIMITIVE_SIZES = {"int64_t": 8, "int32_t": 4, "int16_t": 2, "int8_t": 1, "boolean": 1}
PRIMITIVE_SIZES.update({"double": 8, "float": 4})


def offset_of(message: Any, slot: str) -> int:
    """Where a top-level scalar of ``behavior_tree_t`` starts in the encoded bytes."""
    offset = 8  # the fingerprint
    for name, typename, dimensions in zip(
        message.__slots__, message.__typenames__, message.__dimensions__
    ):
        if name == slot:
            return offset
        value = getattr(message, name)
        if typename.startswith("lcmtypes."):
            items = value if dimensions else [value]
            offset += sum(len(item.encode()) - 8 for item in items)
        else:
            offset += PRIMITIVE_SIZES[typename] * (len(value) if dimensions else 1)
    raise AssertionError(f"no field {slot}")


def patched_count(message_bytes: bytes, slot: str, count: int) -> bytes:
    """The message with the array count ``slot`` patched (LCM cannot encode a bad count)."""
    message = behavior_tree_t.decode(message_bytes)
    offset = offset_of(message, slot)
    assert struct.unpack(">i", message_bytes[offset : offset + 4])[0] == getattr(message, slot)
    return message_bytes[:offset] + struct.pack(">i", count) + message_bytes[offset + 4 :]


@pytest.mark.parametrize("slot", ["number_of_nodes", "number_of_tombstones"])
@pytest.mark.parametrize("count", [-1, -(2**31), 2**31 - 1])
def test_impossible_array_counts_are_refused(good, slot: str, count: int) -> None:
    _, data = good
    assert reason_of(patched_count(data, slot, count)) == "decode"


def test_count_patch_helper_finds_the_counts(good) -> None:
    snapshot, data = good
    message = behavior_tree_t.decode(data)
    assert message.number_of_tombstones == len(snapshot.tombstones) > 0
    for slot in ("number_of_nodes", "number_of_tombstones"):
        same = patched_count(data, slot, getattr(message, slot))
        assert same == data


def per_node_arrays(message: Any) -> list[str]:
    return [
        name
        for name, dimensions in zip(message.__slots__, message.__dimensions__)
        if dimensions == ["number_of_nodes"]
    ]


def set_root_elsewhere(message: Any) -> None:
    message.root_id = 424242


def set_duplicate_id(message: Any) -> None:
    message.node_ids[2] = message.node_ids[1]


def set_zero_id(message: Any) -> None:
    message.node_ids[3] = 0


def set_negative_id(message: Any) -> None:
    message.node_ids[3] = -5


def set_unknown_type_byte(message: Any) -> None:
    message.type_bytes[4] = 99


def set_zero_type_byte(message: Any) -> None:
    message.type_bytes[0] = 0


def set_payload_unannounced(message: Any) -> None:
    _, payload = first_payload(message)
    index = message.node_ids.index(payload.id)
    message.flags[index] &= ~codec.FULL_PAYLOAD


def set_announced_payload_missing(message: Any) -> None:
    name, _ = first_payload(message)
    getattr(message, name).pop(0)
    setattr(message, f"{name}_length", len(getattr(message, name)))


def set_payload_of_another_type(message: Any) -> None:
    # a sequence announced as a fallback: the fallback array has no payload for it
    index = message.type_bytes.index(1)
    message.type_bytes[index] = 2


def set_payload_twice(message: Any) -> None:
    name, payload = first_payload(message)
    getattr(message, name).append(payload)
    setattr(message, f"{name}_length", len(getattr(message, name)))


def set_payload_for_an_unknown_node(message: Any) -> None:
    name, payload = first_payload(message)
    duplicate = type(payload).decode(payload.encode())
    duplicate.id = 777
    getattr(message, name).append(duplicate)
    setattr(message, f"{name}_length", len(getattr(message, name)))


def set_float(target: Any, value: float) -> None:
    for name in target.__slots__:
        if isinstance(getattr(target, name), float):
            setattr(target, name, value)
            return
    raise AssertionError(f"no number field in {type(target).__name__}")


def set_nan_in_a_field(message: Any) -> None:
    set_float(message.arm_action[0].definition, math.nan)


def set_infinity_in_a_status(message: Any) -> None:
    set_float(message.arm_action[0], -math.inf)


def set_nan_in_a_field_record(message: Any) -> None:
    _, payload = first_payload(message)
    set_item(payload.definition, "modified_timestamps_s", 0, math.nan)


def set_negative_field_record_number(message: Any) -> None:
    _, payload = first_payload(message)
    set_item(payload.definition, "modified_numbers", 1, -1)


def set_nan_in_a_location_record(message: Any) -> None:
    message.location_modified_timestamps_s[1] = math.nan


def set_negative_location_number(message: Any) -> None:
    message.location_modified_numbers[0] = -1


def set_nan_position(message: Any) -> None:
    message.positions[2] = math.nan


def set_infinite_previous_position(message: Any) -> None:
    message.previous_positions[2] = math.inf


def set_nan_in_the_root_record(message: Any) -> None:
    message.root_modified.timestamp_s = math.nan


def set_negative_root_number(message: Any) -> None:
    message.root_modified.number = -3


def set_infinity_in_an_execution_record(message: Any) -> None:
    set_item(message.execution_control, "modified_timestamps_s", 2, math.inf)


def set_nan_in_a_tombstone(message: Any) -> None:
    message.tombstone_modified_timestamps_s[0] = math.nan


def set_negative_tombstone_number(message: Any) -> None:
    message.tombstone_modified_numbers[0] = -1


def set_too_many_nodes(message: Any) -> None:
    extra = codec.MAX_NODES + 1 - message.number_of_nodes
    start = max(message.node_ids) + 1
    fill = {"node_ids": None, "type_bytes": 19}
    for name in per_node_arrays(message):
        if name == "node_ids":
            message.node_ids += list(range(start, start + extra))
            continue
        value = fill.get(name, type(getattr(message, name)[0])(0))
        getattr(message, name).extend([value] * extra)
    message.number_of_nodes = codec.MAX_NODES + 1


def set_too_many_tombstones(message: Any) -> None:
    extra = codec.MAX_TOMBSTONES + 1 - message.number_of_tombstones
    message.tombstone_ids += list(range(10**6, 10**6 + extra))
    message.tombstone_modified_numbers += [1] * extra
    message.tombstone_modified_timestamps_s += [1.0] * extra
    message.tombstone_modified_writers += [1] * extra
    message.number_of_tombstones = codec.MAX_TOMBSTONES + 1


def set_bad_role(message: Any) -> None:
    message.sender_role = 7


def set_zero_sender(message: Any) -> None:
    message.sender_id = 0


def set_missing_execution_record(message: Any) -> None:
    drop_last_record(message.execution_control)


def set_negative_execution_index(message: Any) -> None:
    message.execution_control.next_execution_index = -3


def set_missing_field_record(message: Any) -> None:
    _, payload = first_payload(message)
    drop_last_record(payload.definition)


def set_bad_choice(message: Any) -> None:
    for payload in message.walk_action + message.arm_action + message.scene_action:
        for name in payload.definition.__slots__:
            if name.endswith("_type") or name == "side":
                setattr(payload.definition, name, "NOT_A_CHOICE")
                return
    raise AssertionError("no choice field found")


BAD_MESSAGES = {
    "root-not-among-nodes": (set_root_elsewhere, "bad-root"),
    "duplicate-id": (set_duplicate_id, "bad-ids"),
    "zero-id": (set_zero_id, "bad-ids"),
    "negative-id": (set_negative_id, "bad-ids"),
    "unknown-type-byte": (set_unknown_type_byte, "unknown-type"),
    "zero-type-byte": (set_zero_type_byte, "unknown-type"),
    "payload-not-announced": (set_payload_unannounced, "bad-payload"),
    "announced-payload-missing": (set_announced_payload_missing, "bad-payload"),
    "payload-of-another-type": (set_payload_of_another_type, "bad-payload"),
    "payload-twice": (set_payload_twice, "bad-payload"),
    "payload-for-an-unknown-node": (set_payload_for_an_unknown_node, "bad-payload"),
    "nan-in-a-field": (set_nan_in_a_field, "bad-value"),
    "infinity-in-a-status": (set_infinity_in_a_status, "bad-value"),
    "nan-in-a-field-record": (set_nan_in_a_field_record, "bad-value"),
    "negative-field-record-number": (set_negative_field_record_number, "bad-value"),
    "missing-field-record": (set_missing_field_record, "bad-value"),
    "nan-in-a-location-record": (set_nan_in_a_location_record, "bad-record"),
    "negative-location-number": (set_negative_location_number, "bad-record"),
    "nan-position": (set_nan_position, "bad-position"),
    "infinite-previous-position": (set_infinite_previous_position, "bad-position"),
    "nan-in-the-root-record": (set_nan_in_the_root_record, "bad-record"),
    "negative-root-number": (set_negative_root_number, "bad-record"),
    "infinity-in-an-execution-record": (set_infinity_in_an_execution_record, "bad-record"),
    "nan-in-a-tombstone": (set_nan_in_a_tombstone, "bad-record"),
    "negative-tombstone-number": (set_negative_tombstone_number, "bad-record"),
    "too-many-nodes": (set_too_many_nodes, "too-large"),
    "too-many-tombstones": (set_too_many_tombstones, "too-large"),
    "bad-role": (set_bad_role, "bad-role"),
    "zero-sender": (set_zero_sender, "bad-sender"),
    "missing-execution-record": (set_missing_execution_record, "bad-control"),
    "negative-execution-index": (set_negative_execution_index, "bad-value"),
    "bad-choice": (set_bad_choice, "bad-value"),
}


@pytest.mark.parametrize("case", list(BAD_MESSAGES))
def test_bad_message_is_refused_with_its_reason(good, case: str) -> None:
    _, data = good
    change, reason = BAD_MESSAGES[case]

    assert reason_of(altered(data, change)) == reason


def test_unaltered_reencoding_still_decodes(good) -> None:
    # the alteration helper itself changes nothing
    snapshot, data = good
    assert snapshot_content(codec.decode(altered(data, lambda message: None))) == (
        snapshot_content(snapshot)
    )


def replica_view(replica: TreeReplica) -> Any:
    return (
        replica.root_id,
        [
            (state.id, state.parent.id if state.parent else 0, definition_content(state.definition))
            for state in replica.tree or ()
        ],
        {state.id: state.values() for state in replica.tree or ()},
        {name: (field.value, field.modified) for name, field in replica.control.fields.items()},
        replica.waiting_for_data,
        replica.statistics.applied,
        replica.statistics.lost,
        dict(replica.statistics.peers),
    )


def test_bad_bytes_fed_to_a_replica_change_nothing_and_are_counted(good) -> None:
    snapshot, data = good
    operator = TreeReplica(ReplicaRole.OPERATOR, OPERATOR_ID)
    operator.receive(codec.decode(data))
    operator.apply_received(0.0)
    before = replica_view(operator)
    bad = [(altered(data, change), reason) for change, reason in BAD_MESSAGES.values()]
    bad += [(data[:100], "decode"), (heartbeat_t().encode(), "decode")]

    for message_bytes, _ in bad:
        try:
            operator.receive(codec.decode(message_bytes))
        except SyncMessageError as error:
            operator.reject(error)
        operator.apply_received(0.1)

    assert replica_view(operator) == before
    expected: dict[str, int] = {}
    for _, reason in bad:
        expected[reason] = expected.get(reason, 0) + 1
    assert dict(operator.statistics.rejected) == expected
    assert operator.statistics.received == 1 + len(bad)
    assert operator.statistics.last_rejection.startswith("decode: ")


def test_partial_snapshot_may_leave_the_root_out(good) -> None:
    # only changed headers travel between complete sets; the root reference is still checked
    # against the nodes when the set is complete
    _, data = good

    def partial_without_root(message: Any) -> None:
        message.all_headers = False
        index = message.node_ids.index(message.root_id)
        for name in per_node_arrays(message):
            del getattr(message, name)[index]
        message.number_of_nodes -= 1
        for name in message.__slots__:
            payloads = getattr(message, name)
            if isinstance(payloads, list) and payloads and hasattr(payloads[0], "definition"):
                kept = [payload for payload in payloads if payload.id != message.root_id]
                setattr(message, name, kept)
                setattr(message, f"{name}_length", len(kept))

    decoded = codec.decode(altered(data, partial_without_root))

    assert not decoded.all_headers
    assert decoded.root_id not in {header.node_id for header in decoded.headers}


def test_node_locations_survive_the_wire_exactly() -> None:
    robot = TreeReplica(ReplicaRole.ROBOT, ROBOT_ID)
    robot.replace_root(ActionSequenceDefinition(name="root"))
    for name in ("a", "b", "c"):
        robot.insert(WaitActionDefinition(name=name), robot.root_id, 0)
    for _ in range(30):  # bisect: each move puts a node between its two neighbours
        robot.move(robot.tree.root.children[2].id, robot.root_id, 1)
    snapshot = robot.publish(1)

    decoded = codec.decode(codec.encode(snapshot))

    assert [header.location for header in decoded.headers] == [
        header.location for header in snapshot.headers
    ]


def test_text_the_wire_cannot_carry_is_refused_when_written() -> None:
    # json.loads gives a lone surrogate for "\ud800"; LCM's UTF-8 encoder cannot carry it
    robot = TreeReplica(ReplicaRole.ROBOT, ROBOT_ID)
    robot.replace_root(ActionSequenceDefinition(name="root"))
    robot.insert(WaitActionDefinition(name="w"), robot.root_id, 0)
    leaf = robot.tree.leaves()[0]

    with pytest.raises(BehaviorDefinitionError):
        robot.set_field(leaf.id, "name", "bad \ud800 name")
    codec.encode(robot.publish(1))  # and the replica can still publish
