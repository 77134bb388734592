"""Declaration of one replicated field: its JSON name, value type, default, and doc."""

from __future__ import annotations

import re
from typing import Any

from behaviors.values.value_type import ValueType


def snake_case(json_name: str) -> str:
    """``pitchInDegrees`` -> ``pitch_in_degrees``: the LCM and Python name of a JSON field."""
    return re.sub(r"(?<!^)(?=[A-Z])", "_", json_name).lower()


class FieldSpec:
    """A bidirectional field of a definition (authored content) or of the execution control.

    Declared as a class attribute; on instances it reads and writes the field's value, stamping
    each write with the owner's modification stamper.

    Args:
        json_name: the camelCase name in files.
        value_type: how the value is checked and converted.
        default: the value a missing field takes.
        doc: what the field means, with its unit.
    """

    owned_by_robot = False

    def __init__(self, json_name: str, value_type: ValueType, default: Any, doc: str = "") -> None:
        self.json_name = json_name
        self.lcm_name = snake_case(json_name)
        self.value_type = value_type
        self.default = value_type.validate(default)
        self.doc = doc

    def __set_name__(self, owner: type, name: str) -> None:
        if name != self.lcm_name:
            raise TypeError(
                f"{owner.__name__}.{name} must be named {self.lcm_name} "
                f"after its JSON name {self.json_name}"
            )

    def __get__(self, instance: Any, owner: type | None = None) -> Any:
        if instance is None:
            return self
        return instance.fields[self.json_name].value

    def __set__(self, instance: Any, value: Any) -> None:
        instance.fields[self.json_name].write(self.value_type.validate(value), instance.stamper)
        instance.revision += 1
        if instance.on_write is not None:
            instance.on_write()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.json_name!r})"


class StatusSpec(FieldSpec):
    """A robot-owned status field of a runtime state: written by the robot, mirrored elsewhere."""

    owned_by_robot = True

    def __set__(self, instance: Any, value: Any) -> None:
        field = instance.fields[self.json_name]
        field.write(self.value_type.validate(value), instance.role)
        instance.revision += 1
        if field.fresh and instance.on_write is not None:  # a new value, not yet published
            instance.on_write()
