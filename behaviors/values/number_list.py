"""A list of numbers with one unit, such as joint angles."""

from __future__ import annotations

from typing import Any

from behaviors.values.scalar_types import Number
from behaviors.values.value_error import InvalidValueError
from behaviors.values.value_type import ValueType


class NumberList(ValueType):
    """A list of finite numbers, optionally of a fixed length; held as a tuple.

    Args:
        unit: unit of every element.
        length: required length, or None for any.
        decimals: digits kept in files.
    """

    def __init__(self, unit: str, length: int | None = None, decimals: int = 3) -> None:
        self.element = Number(unit, decimals)
        self.length = length
        size = f"{length} " if length is not None else ""
        self.description = (
            f"a list of {size}numbers [{unit}]" if unit else f"a list of {size}numbers"
        )

    def from_json(self, raw: Any) -> tuple[float, ...]:
        if not isinstance(raw, (list, tuple)):
            raise InvalidValueError(f"expected {self.description}")
        if self.length is not None and len(raw) != self.length:
            raise InvalidValueError(f"expected {self.length} numbers, got {len(raw)}")
        values = []
        for index, item in enumerate(raw):
            try:
                values.append(self.element.from_json(item))
            except InvalidValueError as error:
                raise error.under(f"[{index}]") from None
        return tuple(values)

    def to_json(self, value: tuple[float, ...]) -> list[float]:
        return [self.element.to_json(item) for item in value]

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [f"int32_t {lcm_name}_length;", f"double {lcm_name}[{lcm_name}_length];"]

    def to_lcm(self, message: Any, lcm_name: str, value: tuple[float, ...]) -> None:
        setattr(message, f"{lcm_name}_length", len(value))
        setattr(message, lcm_name, [float(item) for item in value])

    def from_lcm(self, message: Any, lcm_name: str) -> tuple[float, ...]:
        return self.from_json(list(getattr(message, lcm_name)))
