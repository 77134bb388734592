"""The base of every field value type: validation, JSON, and LCM conversion."""

from __future__ import annotations

import abc
from typing import Any


class ValueType(abc.ABC):
    """How one kind of field value is checked, written to JSON and carried over LCM.

    JSON values are what ``json.load`` gives; Python values are what definitions hold (immutable:
    a field changes by replacement, which is what stamps its last-modified record).
    """

    description: str = "a value"

    @abc.abstractmethod
    def from_json(self, raw: Any) -> Any:
        """Check a JSON value and return the Python value; raise InvalidValueError."""

    @abc.abstractmethod
    def to_json(self, value: Any) -> Any:
        """The JSON value, rounded for people to read."""

    def validate(self, value: Any) -> Any:
        """Check a value set from code: the same rules as JSON (tuples accepted for lists)."""
        return self.from_json(value)

    @abc.abstractmethod
    def lcm_declarations(self, lcm_name: str) -> list[str]:
        """Lines of the ``.lcm`` struct that carry this value (for schema generation)."""

    @abc.abstractmethod
    def to_lcm(self, message: Any, lcm_name: str, value: Any) -> None:
        """Store the value into the fields of an LCM message."""

    @abc.abstractmethod
    def from_lcm(self, message: Any, lcm_name: str) -> Any:
        """Read the value from the fields of an LCM message; raise InvalidValueError."""

    def nested_lcm_types(self) -> dict[str, list[str]]:
        """LCM structs this value needs besides its own fields: name -> declaration lines."""
        return {}
