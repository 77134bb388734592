"""Nested JSON objects: a record of named fields, and a list of records."""

from __future__ import annotations

import difflib
import functools
import importlib
from collections.abc import Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from behaviors.values.value_error import InvalidValueError
from behaviors.values.value_type import ValueType

if TYPE_CHECKING:
    from behaviors.fields.field_spec import FieldSpec


@functools.cache
def lcm_class(type_name: str) -> Any:
    """The generated LCM class named ``type_name`` (e.g. ``authored_pose_t``), looked up once."""
    module = importlib.import_module(f"lcmtypes.{type_name}")
    return getattr(module, type_name)


class Record(ValueType):
    """A nested object with named fields, held as a read-only mapping of JSON name to value.

    Missing keys take their default (the loader reports fields missing at node level; inside a
    record the defaults are part of the format, e.g. a pose without roll). Unknown keys are errors.

    Args:
        lcm_type: name of the LCM struct that carries the record.
        fields: the record's fields, in file order.
    """

    def __init__(self, lcm_type: str, fields: tuple[FieldSpec, ...]) -> None:
        self.lcm_type = lcm_type
        self.fields = fields
        self.description = "an object with " + ", ".join(f.json_name for f in fields)

    def default(self, **overrides: Any) -> Mapping[str, Any]:
        """A record of the field defaults, with some replaced."""
        values = {spec.json_name: spec.default for spec in self.fields}
        values.update(overrides)
        return self.validate(values)

    def from_json(self, raw: Any) -> Mapping[str, Any]:
        if not isinstance(raw, Mapping):
            raise InvalidValueError(f"expected {self.description}")
        known = [spec.json_name for spec in self.fields]
        for key in raw:
            if key not in known:
                close = difflib.get_close_matches(key, known, n=1)
                hint = f"; did you mean '{close[0]}'?" if close else f"; known: {', '.join(known)}"
                raise InvalidValueError(f"unknown field '{key}'{hint}", f".{key}")
        values = {}
        for spec in self.fields:
            if spec.json_name not in raw:
                values[spec.json_name] = spec.default
                continue
            try:
                values[spec.json_name] = spec.value_type.from_json(raw[spec.json_name])
            except InvalidValueError as error:
                raise error.under(f".{spec.json_name}") from None
        return MappingProxyType(values)

    def to_json(self, value: Mapping[str, Any]) -> dict[str, Any]:
        return {
            spec.json_name: spec.value_type.to_json(value[spec.json_name]) for spec in self.fields
        }

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [f"{self.lcm_type} {lcm_name};"]

    def nested_lcm_types(self) -> dict[str, list[str]]:
        types: dict[str, list[str]] = {}
        lines: list[str] = []
        for spec in self.fields:
            types.update(spec.value_type.nested_lcm_types())
            lines += spec.value_type.lcm_declarations(spec.lcm_name)
        types[self.lcm_type] = lines
        return types

    def to_message(self, value: Mapping[str, Any]) -> Any:
        """The LCM struct of a record."""
        message = lcm_class(self.lcm_type)()
        for spec in self.fields:
            spec.value_type.to_lcm(message, spec.lcm_name, value[spec.json_name])
        return message

    def from_message(self, message: Any) -> Mapping[str, Any]:
        """The record carried by an LCM struct."""
        values = {}
        for spec in self.fields:
            try:
                values[spec.json_name] = spec.value_type.from_lcm(message, spec.lcm_name)
            except InvalidValueError as error:
                raise error.under(f".{spec.json_name}") from None
        return MappingProxyType(values)

    def to_lcm(self, message: Any, lcm_name: str, value: Mapping[str, Any]) -> None:
        setattr(message, lcm_name, self.to_message(value))

    def from_lcm(self, message: Any, lcm_name: str) -> Mapping[str, Any]:
        return self.from_message(getattr(message, lcm_name))


class RecordList(ValueType):
    """A list of records of one kind (footsteps, waypoints), held as a tuple."""

    def __init__(self, item: Record) -> None:
        self.item = item
        self.description = f"a list of objects with {', '.join(f.json_name for f in item.fields)}"

    def from_json(self, raw: Any) -> tuple[Mapping[str, Any], ...]:
        if not isinstance(raw, (list, tuple)):
            raise InvalidValueError(f"expected {self.description}")
        items = []
        for index, entry in enumerate(raw):
            try:
                items.append(self.item.from_json(entry))
            except InvalidValueError as error:
                raise error.under(f"[{index}]") from None
        return tuple(items)

    def to_json(self, value: tuple[Mapping[str, Any], ...]) -> list[dict[str, Any]]:
        return [self.item.to_json(entry) for entry in value]

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [
            f"int32_t {lcm_name}_length;",
            f"{self.item.lcm_type} {lcm_name}[{lcm_name}_length];",
        ]

    def nested_lcm_types(self) -> dict[str, list[str]]:
        return self.item.nested_lcm_types()

    def to_lcm(self, message: Any, lcm_name: str, value: tuple[Mapping[str, Any], ...]) -> None:
        setattr(message, f"{lcm_name}_length", len(value))
        setattr(message, lcm_name, [self.item.to_message(entry) for entry in value])

    def from_lcm(self, message: Any, lcm_name: str) -> tuple[Mapping[str, Any], ...]:
        items = []
        for index, entry in enumerate(getattr(message, lcm_name)):
            try:
                items.append(self.item.from_message(entry))
            except InvalidValueError as error:
                raise error.under(f"[{index}]") from None
        return tuple(items)
