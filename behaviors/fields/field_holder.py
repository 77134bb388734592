"""The base of objects made of declared fields: definitions, states, execution control."""

from __future__ import annotations

import math
from collections.abc import Callable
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


def record_to_lcm(record: LastModified) -> Any:
    """The ``last_modified_t`` of a record."""
    message = lcm_class("last_modified_t")()
    message.number, message.timestamp_s, message.writer_id = record
    return message


def record_from_lcm(message: Any) -> LastModified:
    """A record from its ``last_modified_t``; refuses negative numbers and bad timestamps."""
    if message.number < 0 or not math.isfinite(message.timestamp_s):
        raise InvalidValueError(
            f"bad last-modified record: number {message.number}, timestamp {message.timestamp_s}"
        )
    return LastModified(message.number, message.timestamp_s, message.writer_id)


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

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        specs: dict[str, FieldSpec] = {}
        for klass in reversed(cls.__mro__):
            for value in vars(klass).values():
                if isinstance(value, FieldSpec):
                    specs.setdefault(value.json_name, value)
        cls.specs = tuple(specs.values())
        cls.bidirectional_specs = tuple(spec for spec in cls.specs if not spec.owned_by_robot)

    def __init__(
        self,
        stamper: ModificationStamper = UNREPLICATED,
        role: ReplicaRole = ReplicaRole.ROBOT,
        **values: Any,
    ) -> None:
        self.revision = 0
        self.on_write: Callable[[], None] | None = None
        self.stamper = stamper
        self.role = role
        self.fields: dict[str, BidirectionalField[Any] | RobotOwnedField[Any]] = {
            spec.json_name: (
                RobotOwnedField(spec.default)
                if spec.owned_by_robot
                else BidirectionalField(spec.default)
            )
            for spec in self.specs
        }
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
        for spec in self.specs:
            spec.value_type.to_lcm(message, spec.lcm_name, fields[spec.json_name].value)
        if self.bidirectional_specs:
            records = [
                record_to_lcm(fields[spec.json_name].modified)  # type: ignore[union-attr]
                for spec in self.bidirectional_specs
            ]
            message.modified_length = len(records)
            message.modified = records

    @classmethod
    def read_lcm(cls, message: Any) -> tuple[dict[str, Any], dict[str, LastModified]]:
        """Field values and the bidirectional fields' records of a message; all checked."""
        bidirectional = cls.bidirectional_specs
        if bidirectional and len(message.modified) != len(bidirectional):
            raise InvalidValueError(
                f"{cls.__name__}: {len(message.modified)} modification records for "
                f"{len(bidirectional)} fields"
            )
        values = {}
        for spec in cls.specs:
            try:
                values[spec.json_name] = spec.value_type.from_lcm(message, spec.lcm_name)
            except InvalidValueError as error:
                raise error.under(spec.json_name) from None
        records = {
            spec.json_name: record_from_lcm(record)
            for spec, record in zip(bidirectional, message.modified if bidirectional else ())
        }
        return values, records

    def values(self) -> dict[str, Any]:
        """JSON name -> current value of every field."""
        return {name: field.value for name, field in self.fields.items()}
