"""Scalar value types: numbers with units, integers, booleans, text, and choices."""

from __future__ import annotations

import difflib
import math
import numbers
from typing import Any

from behaviors.values.value_error import InvalidValueError
from behaviors.values.value_type import ValueType

INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1


def _is_number(raw: Any) -> bool:
    # numbers.Real admits numpy scalars; bool is an int in Python but never a number in a file.
    # The exact built-in types first: the abstract check is slow, and decoding calls this a lot.
    kind = type(raw)
    if kind is float or kind is int:
        return True
    return isinstance(raw, numbers.Real) and not isinstance(raw, bool)


class Number(ValueType):
    """A finite real number with a unit, rounded to ``decimals`` in files.

    Args:
        unit: the unit, for messages and docs ("m", "deg", "s", "" for none).
        decimals: digits kept in files (3 for metres and seconds).
        minimum: smallest accepted value, or None.
    """

    def __init__(self, unit: str, decimals: int = 3, minimum: float | None = None) -> None:
        self.unit = unit
        self.decimals = decimals
        self.minimum = minimum
        self.description = f"a number [{unit}]" if unit else "a number"

    def from_json(self, raw: Any) -> float:
        if not _is_number(raw):
            raise InvalidValueError(f"expected {self.description}, got {_describe(raw)}")
        try:
            value = float(raw)
        except OverflowError:
            raise InvalidValueError(f"a {len(str(raw))}-digit number is too large") from None
        if not math.isfinite(value):
            raise InvalidValueError(
                f"expected a finite number, got {raw!r}; NaN and infinity are not allowed"
            )
        if self.minimum is not None and value < self.minimum:
            raise InvalidValueError(f"expected at least {self.minimum:g}, got {value:g}")
        return value

    def to_json(self, value: float) -> float:
        return round(float(value), self.decimals) + 0.0  # + 0.0 turns -0.0 into 0.0

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [f"double {lcm_name};"]

    def to_lcm(self, message: Any, lcm_name: str, value: float) -> None:
        setattr(message, lcm_name, float(value))

    def from_lcm(self, message: Any, lcm_name: str) -> float:
        return self.from_json(getattr(message, lcm_name))


class Integer(ValueType):
    """A whole number (counts, indices) that fits the wire's 32 bits, optionally bounded below."""

    def __init__(self, minimum: int | None = None) -> None:
        self.minimum = INT32_MIN if minimum is None else minimum
        self.description = "a whole number"

    def from_json(self, raw: Any) -> int:
        if isinstance(raw, bool) or not isinstance(raw, numbers.Integral):
            raise InvalidValueError(f"expected {self.description}, got {_describe(raw)}")
        value = int(raw)
        if value < self.minimum:
            raise InvalidValueError(f"expected at least {self.minimum}, got {value}")
        if value > INT32_MAX:
            raise InvalidValueError(f"{value} is too large; at most {INT32_MAX}")
        return value

    def to_json(self, value: int) -> int:
        return int(value)

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [f"int32_t {lcm_name};"]

    def to_lcm(self, message: Any, lcm_name: str, value: int) -> None:
        setattr(message, lcm_name, int(value))

    def from_lcm(self, message: Any, lcm_name: str) -> int:
        return self.from_json(getattr(message, lcm_name))


class Boolean(ValueType):
    """true or false."""

    description = "true or false"

    def from_json(self, raw: Any) -> bool:
        if not isinstance(raw, bool):
            raise InvalidValueError(f"expected {self.description}, got {_describe(raw)}")
        return raw

    def to_json(self, value: bool) -> bool:
        return bool(value)

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [f"boolean {lcm_name};"]

    def to_lcm(self, message: Any, lcm_name: str, value: bool) -> None:
        setattr(message, lcm_name, bool(value))

    def from_lcm(self, message: Any, lcm_name: str) -> bool:
        return bool(getattr(message, lcm_name))


class Text(ValueType):
    """A string: names, notes, frame names, file names."""

    description = "a string"

    def from_json(self, raw: Any) -> str:
        if not isinstance(raw, str):
            raise InvalidValueError(f"expected {self.description}, got {_describe(raw)}")
        try:
            raw.encode("utf-8")
        except UnicodeEncodeError as error:
            # json.loads turns "\ud800" into a lone surrogate, which LCM cannot carry
            raise InvalidValueError(
                f"the text has a lone surrogate at character {error.start}; use real Unicode "
                "characters"
            ) from None
        return raw

    def to_json(self, value: str) -> str:
        return str(value)

    def lcm_declarations(self, lcm_name: str) -> list[str]:
        return [f"string {lcm_name};"]

    def to_lcm(self, message: Any, lcm_name: str, value: str) -> None:
        setattr(message, lcm_name, value)

    def from_lcm(self, message: Any, lcm_name: str) -> str:
        return self.from_json(getattr(message, lcm_name))


class Choice(Text):
    """One of a fixed set of upper-case names (an enum written as its name)."""

    def __init__(self, *options: str) -> None:
        self.options = options
        self.description = "one of " + ", ".join(options)

    def from_json(self, raw: Any) -> str:
        value = super().from_json(raw)
        if value not in self.options:
            close = difflib.get_close_matches(value.upper(), self.options, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise InvalidValueError(f"'{value}' is not {self.description}{hint}")
        return value


def _describe(raw: Any) -> str:
    """A short description of a JSON value for error messages."""
    if isinstance(raw, list):
        return "a list"
    if isinstance(raw, dict):
        return "an object"
    if raw is None:
        return "null"
    kind = (
        "a boolean"
        if isinstance(raw, bool)
        else "a string"
        if isinstance(raw, str)
        else ("a number")
    )
    return f"{kind} {raw!r}"
