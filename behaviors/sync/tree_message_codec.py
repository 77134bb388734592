"""``behavior_tree_t`` bytes <-> TreeSnapshot, validating everything before anything is used."""

from __future__ import annotations

import math
from collections.abc import Sequence
from itertools import repeat
from typing import Any

from behaviors.fields.field_holder import record_to_lcm, records_from_columns
from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.registry.node_registry import NODE_TYPES, by_type_byte
from behaviors.sync.node_location import NodeLocation
from behaviors.sync.replica_message import decode_replica_message
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_snapshot import NodeHeader, NodePayload, TreeSnapshot
from behaviors.tree.execution_control import ExecutionControl
from behaviors.values.record import lcm_class
from behaviors.values.value_error import InvalidValueError

MAX_NODES = 20_000
MAX_TOMBSTONES = 100_000
FULL_PAYLOAD = 1
NEEDS_FULL_DATA = 2

_TREE = lcm_class("behavior_tree_t")
_CONTROL = lcm_class("execution_control_t")
TYPE_BYTES = frozenset(row.type_byte for row in NODE_TYPES)


def _record(number: int, timestamp_s: float, writer_id: int, what: str) -> LastModified:
    if number < 0 or not math.isfinite(timestamp_s):
        raise SyncMessageError("bad-record", f"{what}: number {number}, timestamp {timestamp_s}")
    return LastModified(number, timestamp_s, writer_id)


def encode(snapshot: TreeSnapshot) -> bytes:
    """The bytes of a snapshot."""
    message = _TREE()
    message.utime = snapshot.utime
    message.sender_id = snapshot.sender_id
    message.sender_role = int(snapshot.sender_role)
    message.update_number = snapshot.update_number
    message.robot_id = snapshot.robot_id
    message.root_id = snapshot.root_id
    message.root_modified = record_to_lcm(snapshot.root_modified)
    control = _CONTROL()
    records = []
    for spec in ExecutionControl.specs:
        value, record = snapshot.execution[spec.json_name]
        spec.value_type.to_lcm(control, spec.lcm_name, value)
        records.append(record)
    control.modified_length = len(records)
    control.modified_numbers, control.modified_timestamps_s, control.modified_writers = zip(
        *records
    )
    control.manual_step_requests = snapshot.manual_step_requests
    control.failure_reset_requests = snapshot.failure_reset_requests
    control.stop_requests = snapshot.stop_requests
    message.execution_control = control
    headers = snapshot.headers
    message.all_headers = snapshot.all_headers
    message.number_of_nodes = len(headers)
    # column by column: a complete set of headers (every second) has every node of the tree
    (
        message.node_ids,
        message.type_bytes,
        locations,
        message.content_hashes,
        message.status_versions,
        needs_full_data,
    ) = zip(*headers) if headers else ((),) * 6
    (
        message.parent_ids,
        message.positions,
        location_records,
        message.previous_parent_ids,
        message.previous_positions,
    ) = zip(*locations) if headers else ((),) * 5
    (
        message.location_modified_numbers,
        message.location_modified_timestamps_s,
        message.location_modified_writers,
    ) = zip(*location_records) if headers else ((),) * 3
    payloads = snapshot.payloads
    message.flags = [
        (FULL_PAYLOAD if node_id in payloads else 0) | (NEEDS_FULL_DATA if needs else 0)
        for node_id, needs in zip(message.node_ids, needs_full_data)
    ]
    tombstones = sorted(snapshot.tombstones.items())
    message.number_of_tombstones = len(tombstones)
    message.tombstone_ids = [node_id for node_id, _ in tombstones]
    message.tombstone_modified_numbers = [record.number for _, record in tombstones]
    message.tombstone_modified_timestamps_s = [record.timestamp_s for _, record in tombstones]
    message.tombstone_modified_writers = [record.writer_id for _, record in tombstones]
    by_type: dict[int, list[Any]] = {row.type_byte: [] for row in NODE_TYPES}
    for header in headers:
        payload = snapshot.payloads.get(header.node_id)
        if payload is not None:
            state_class = by_type_byte(header.type_byte).state_class
            by_type[header.type_byte].append(
                state_class.payload_message(header.node_id, payload.definition, payload.status)
            )
    for row in NODE_TYPES:
        setattr(message, f"{row.stem}_length", len(by_type[row.type_byte]))
        setattr(message, row.stem, by_type[row.type_byte])
    return bytes(message.encode())


def decode(data: bytes) -> TreeSnapshot:
    """A validated snapshot from bytes; raises SyncMessageError naming the problem."""
    message = decode_replica_message(_TREE, data)
    count = message.number_of_nodes
    if not 0 <= count <= MAX_NODES or not 0 <= message.number_of_tombstones <= MAX_TOMBSTONES:
        raise SyncMessageError(
            "too-large", f"{count} nodes and {message.number_of_tombstones} tombstones"
        )
    ids = list(message.node_ids)
    if len(set(ids)) != len(ids) or any(node_id <= 0 for node_id in ids):
        raise SyncMessageError("bad-ids", "node ids repeat or are not positive")
    if message.all_headers and message.root_id != 0 and message.root_id not in set(ids):
        raise SyncMessageError("bad-root", f"root {message.root_id} is not among the nodes")
    unknown = set(message.type_bytes) - TYPE_BYTES
    if unknown:
        raise SyncMessageError("unknown-type", f"node type bytes {sorted(unknown)} (a newer peer?)")
    records = _records(
        message.location_modified_numbers,
        message.location_modified_timestamps_s,
        message.location_modified_writers,
        "node location",
    )
    tombstone_records = _records(
        message.tombstone_modified_numbers,
        message.tombstone_modified_timestamps_s,
        message.tombstone_modified_writers,
        "tombstone",
    )
    if not all(map(math.isfinite, message.positions)) or not all(
        map(math.isfinite, message.previous_positions)
    ):
        raise SyncMessageError("bad-position", "a node position is not finite")
    # column by column, each tuple made as the NamedTuple's own constructor makes it (a
    # complete set of headers has every node of the tree, and this runs every second)
    new = tuple.__new__
    locations = map(
        new,
        repeat(NodeLocation),
        zip(
            message.parent_ids,
            message.positions,
            records,
            message.previous_parent_ids,
            message.previous_positions,
        ),
    )
    headers: list[NodeHeader] = list(
        map(
            new,
            repeat(NodeHeader),
            zip(
                ids,
                message.type_bytes,
                locations,
                message.content_hashes,
                message.status_versions,
                [bool(flags & NEEDS_FULL_DATA) for flags in message.flags],
            ),
        )
    )
    tombstones = dict(zip(message.tombstone_ids, tombstone_records))
    return TreeSnapshot(
        sender_id=message.sender_id,
        sender_role=ReplicaRole(message.sender_role),
        update_number=message.update_number,
        utime=message.utime,
        robot_id=message.robot_id,
        root_id=message.root_id,
        root_modified=_record(
            message.root_modified.number,
            message.root_modified.timestamp_s,
            message.root_modified.writer_id,
            "root reference",
        ),
        execution=_decode_control(message.execution_control),
        manual_step_requests=message.execution_control.manual_step_requests,
        failure_reset_requests=message.execution_control.failure_reset_requests,
        stop_requests=message.execution_control.stop_requests,
        all_headers=message.all_headers,
        headers=headers,
        payloads=_decode_payloads(message, headers),
        tombstones=tombstones,
    )


def _records(
    numbers: Sequence[int], timestamps_s: Sequence[float], writer_ids: Sequence[int], what: str
) -> list[LastModified]:
    try:
        return records_from_columns(numbers, timestamps_s, writer_ids)
    except InvalidValueError as error:
        raise SyncMessageError("bad-record", f"{what}: {error}") from None


def _decode_control(control: Any) -> dict[str, tuple[Any, LastModified]]:
    specs = ExecutionControl.specs
    counts = {
        control.modified_length,
        len(control.modified_numbers),
        len(control.modified_timestamps_s),
        len(control.modified_writers),
    }
    if counts != {len(specs)}:
        raise SyncMessageError(
            "bad-control", f"{control.modified_length} records for {len(specs)} fields"
        )
    records = _records(
        control.modified_numbers,
        control.modified_timestamps_s,
        control.modified_writers,
        "execution control",
    )
    values = {}
    for spec, record in zip(specs, records):
        try:
            value = spec.value_type.from_lcm(control, spec.lcm_name)
        except InvalidValueError as error:
            raise SyncMessageError("bad-value", f"{spec.json_name}: {error}") from None
        values[spec.json_name] = (value, record)
    return values


def _decode_payloads(message: Any, headers: list[NodeHeader]) -> dict[int, NodePayload]:
    flagged = {
        header.node_id: header.type_byte
        for header, flags in zip(headers, message.flags)
        if flags & FULL_PAYLOAD
    }
    payloads: dict[int, NodePayload] = {}
    for row in NODE_TYPES:
        for payload in getattr(message, row.stem):
            if flagged.get(payload.id) != row.type_byte or payload.id in payloads:
                raise SyncMessageError(
                    "bad-payload",
                    f"{row.json_type} payload for node {payload.id}, which the headers do not "
                    "announce as a full payload of that type",
                )
            # every value is checked here; the definition object is built only if it is used
            definition_class = row.definition_class
            try:
                definition_class.check_type_byte(payload.definition)
                values, records = definition_class.read_lcm(payload.definition)
                status = row.state_class.read_status(payload)
            except InvalidValueError as error:
                raise SyncMessageError(
                    "bad-value", f"node {payload.id} ({row.json_type}): {error}"
                ) from None
            payloads[payload.id] = NodePayload.decoded(definition_class, values, records, status)
    missing = set(flagged) - set(payloads)
    if missing:
        raise SyncMessageError("bad-payload", f"announced payloads missing for {sorted(missing)}")
    return payloads
