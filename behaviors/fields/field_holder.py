"""The base of objects made of declared fields: definitions, states, execution control."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from itertools import repeat
from typing import Any, ClassVar

from behaviors.errors import BehaviorDefinitionError
from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.field_spec import FieldSpec
from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import UNREPLICATED, ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.fields.robot_owned_field import RobotOwnedField
from behaviors.values.record import lcm_class
from behaviors.values.value_error import InvalidValueError

_LAST_MODIFIED = lcm_class("last_modified_t")


def record_to_lcm(record: LastModified) -> Any:
    """The ``last_modified_t`` of a record."""
    message = _LAST_MODIFIED()
    message.number, message.timestamp_s, message.writer_id = record
    return message


def records_from_columns(
    numbers: Sequence[int], timestamps_s: Sequence[float], writer_ids: Sequence[int]
) -> list[LastModified]:
    """Records from their parts, one array per part (as messages carry them).

    Raises:
        InvalidValueError: when a number is negative or a timestamp is not finite.
    """
    if (numbers and min(numbers) < 0) or not all(map(math.isfinite, timestamps_s)):
        raise InvalidValueError(
            "bad last-modified record: a negative number or a non-finite timestamp"
        )
    # made as the NamedTuple's own constructor makes them, without a Python call per record
    return list(map(tuple.__new__, repeat(LastModified), zip(numbers, timestamps_s, writer_ids)))


class FieldHolder:
    """Holds one replicated field per declared spec, in declaration order (base classes first).

    Attributes:
        fields: JSON name -> field (bidirectional or robot-owned).
        stamper: writer id and time that stamp local writes of bidirectional fields.
        role: the replica's role, checked on writes of robot-owned fields.
        revision: counts changes to any field, so derived data (hashes) can be cached.
        on_write: called after a write of a bidirectional field (a local write, a stamp, or a
            merge that won) and after a robot-owned field takes a new value; the tree sets it
            (``TreeChanges``) so that work can follow the change. None: nobody listens.
    """

    specs: ClassVar[tuple[FieldSpec, ...]] = ()
    bidirectional_specs: ClassVar[tuple[FieldSpec, ...]] = ()
    # per class, for the codec's loops (a payload is encoded and decoded field by field every
    # time a node changes): (JSON name, LCM name, the value type's to_lcm / from_lcm)
    _lcm_writers: ClassVar[tuple[tuple[str, str, Callable[[Any, str, Any], None]], ...]] = ()
    _lcm_readers: ClassVar[tuple[tuple[str, str, Callable[[Any, str], Any]], ...]] = ()
    bidirectional_names: ClassVar[tuple[str, ...]] = ()
    _field_kinds: ClassVar[tuple[tuple[str, type, Any], ...]] = ()

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        specs: dict[str, FieldSpec] = {}
        for klass in reversed(cls.__mro__):
            for value in vars(klass).values():
                if isinstance(value, FieldSpec):
                    specs.setdefault(value.json_name, value)
        cls.specs = tuple(specs.values())
        cls.bidirectional_specs = tuple(spec for spec in cls.specs if not spec.owned_by_robot)
        cls._lcm_writers = tuple(
            (spec.json_name, spec.lcm_name, spec.value_type.to_lcm) for spec in cls.specs
        )
        cls._lcm_readers = tuple(
            (spec.json_name, spec.lcm_name, spec.value_type.from_lcm) for spec in cls.specs
        )
        cls.bidirectional_names = tuple(spec.json_name for spec in cls.bidirectional_specs)
        cls._field_kinds = tuple(
            (
                spec.json_name,
                RobotOwnedField if spec.owned_by_robot else BidirectionalField,
                spec.default,
            )
            for spec in cls.specs
        )

    def __init__(
        self,
        stamper: ModificationStamper = UNREPLICATED,
        role: ReplicaRole = ReplicaRole.ROBOT,
        *,
        decoded_fields: dict[str, BidirectionalField[Any] | RobotOwnedField[Any]] | None = None,
        **values: Any,
    ) -> None:
        """Every field at its default, then ``values`` (by LCM name) checked and set.

        ``decoded_fields`` (JSON name -> field, one per spec in order) is taken as the fields
        instead: a decoder that has built them from a message passes them, not building the
        defaults only to replace them.
        """
        self.revision = 0
        self.on_write: Callable[[], None] | None = None
        self.stamper = stamper
        self.role = role
        self.fields: dict[str, BidirectionalField[Any] | RobotOwnedField[Any]] = (
            decoded_fields
            if decoded_fields is not None
            else {name: kind(default) for name, kind, default in self._field_kinds}
        )
        by_name = {spec.lcm_name: spec for spec in self.specs} if values else {}
        for name, value in values.items():
            spec = by_name.get(name)
            if spec is None:
                raise BehaviorDefinitionError(
                    f"{type(self).__name__} has no field {name!r}; fields: {', '.join(by_name)}"
                )
            try:
                self.fields[spec.json_name].value = spec.value_type.validate(value)
            except InvalidValueError as error:
                raise error.under(spec.json_name) from None

    @classmethod
    def spec(cls, json_name: str) -> FieldSpec:
        """The spec of a field by JSON name; raises KeyError."""
        for spec in cls.specs:
            if spec.json_name == json_name:
                return spec
        raise KeyError(json_name)

    def stamp_all(self) -> None:
        """Record a local write of every bidirectional field, as a new node's creator does.

        A node made on one replica then carries records newer than the empty defaults another
        replica builds before its payload arrives, so the payload wins there.
        """
        for field in self.fields.values():
            if isinstance(field, BidirectionalField):
                field.write(field.value, self.stamper)
        self.revision += 1
        if self.on_write is not None:
            self.on_write()

    def modified(self, json_name: str) -> LastModified:
        """The last-modified record of a bidirectional field."""
        field = self.fields[json_name]
        assert isinstance(field, BidirectionalField), f"{json_name} is robot-owned status"
        return field.modified

    def merge_field(self, json_name: str, value: Any, modified: LastModified) -> bool:
        """Merge a received write of one bidirectional field; return whether it won."""
        field = self.fields[json_name]
        assert isinstance(field, BidirectionalField)
        if field.merge(value, modified):
            self.revision += 1
            if self.on_write is not None:
                self.on_write()
            return True
        return False

    def write_lcm(self, message: Any) -> None:
        """Store every field into an LCM message, with one record per bidirectional field."""
        fields = self.fields
        for json_name, lcm_name, to_lcm in self._lcm_writers:
            to_lcm(message, lcm_name, fields[json_name].value)
        names = self.bidirectional_names
        if names:
            message.modified_length = len(names)
            (
                message.modified_numbers,
                message.modified_timestamps_s,
                message.modified_writers,
            ) = zip(*[fields[name].modified for name in names])  # type: ignore[union-attr]

    @classmethod
    def read_lcm(cls, message: Any) -> tuple[dict[str, Any], dict[str, LastModified]]:
        """Field values and the bidirectional fields' records of a message; all checked."""
        names = cls.bidirectional_names
        if names and not (
            message.modified_length
            == len(message.modified_numbers)
            == len(message.modified_timestamps_s)
            == len(message.modified_writers)
            == len(names)
        ):
            raise InvalidValueError(
                f"{cls.__name__}: {message.modified_length} modification records for "
                f"{len(names)} fields"
            )
        values = {}
        for json_name, lcm_name, from_lcm in cls._lcm_readers:
            try:
                values[json_name] = from_lcm(message, lcm_name)
            except InvalidValueError as error:
                raise error.under(json_name) from None
        if not names:
            return values, {}
        records = records_from_columns(
            message.modified_numbers, message.modified_timestamps_s, message.modified_writers
        )
        return values, dict(zip(names, records))

    def values(self) -> dict[str, Any]:
        """JSON name -> current value of every field."""
        return {name: field.value for name, field in self.fields.items()}
