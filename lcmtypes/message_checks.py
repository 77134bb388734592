"""Checks every decoded message passes at the guarded edge: finite floats, sane array lengths."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import Any

FLOAT_TYPES = frozenset({"double", "float"})
# Integers that every message of the stack uses as a count or a time cannot be negative.
_NON_NEGATIVE_NAMES = frozenset({"utime"})


class MessageRefused(ValueError):
    """A message that decoded but is unusable; the guarded edge counts it under ``reason``.

    Attributes:
        reason: a short, stable key for counting (``non-finite``, ``out-of-range``, ...).
    """

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(detail)
        self.reason = reason


def check_message(message: Any) -> None:
    """Refuse a message with a NaN or infinite float, a negative length or a negative utime.

    Nested messages are checked the same way; byte arrays and strings are not looked into.

    Raises:
        MessageRefused: naming the first bad field (``reason`` ``non-finite`` or
            ``out-of-range``).
    """
    _plan(type(message))(message, type(message).__name__)


Check = Callable[[Any, str], None]
_PLANS: dict[type[Any], Check] = {}


def _plan(cls: type[Any]) -> Check:
    # One closure per field that can be bad, built once per class: most fields need no check.
    plan = _PLANS.get(cls)
    if plan is None:
        plan = _PLANS[cls] = _build_plan(cls)
    return plan


def _build_plan(cls: type[Any]) -> Check:
    lengths = {d for dims in cls.__dimensions__ for d in dims or [] if isinstance(d, str)}
    steps: list[Check] = []
    for name, typename, dimensions in zip(cls.__slots__, cls.__typenames__, cls.__dimensions__):
        depth = len(dimensions or [])
        if name in lengths or name in _NON_NEGATIVE_NAMES:
            steps.append(_non_negative(name))
        elif typename in FLOAT_TYPES:
            steps.append(_finite(name, depth))
        elif typename.startswith("lcmtypes."):
            steps.append(_nested(name, depth))

    def check(message: Any, where: str) -> None:
        for step in steps:
            step(message, where)

    return check


def _non_negative(name: str) -> Check:
    def check(message: Any, where: str) -> None:
        value = getattr(message, name)
        if value < 0:
            raise MessageRefused("out-of-range", f"{where}.{name} is {value}, must be >= 0")

    return check


def _flatten(value: Any, depth: int) -> Iterable[Any]:
    if depth <= 1:
        return value
    return [item for inner in value for item in _flatten(inner, depth - 1)]


def _finite(name: str, depth: int) -> Check:
    def check(message: Any, where: str) -> None:
        value = getattr(message, name)
        values = [value] if depth == 0 else _flatten(value, depth)
        # one C-level sum is finite when every term is; only then is the slow scan skipped
        if math.isfinite(sum(values)):
            return
        bad = next((v for v in values if not math.isfinite(v)), None)
        if bad is not None:
            raise MessageRefused("non-finite", f"{where}.{name} holds {bad}")

    return check


def _nested(name: str, depth: int) -> Check:
    def check(message: Any, where: str) -> None:
        value = getattr(message, name)
        items = [value] if depth == 0 else _flatten(value, depth)
        for index, item in enumerate(items):
            label = f"{where}.{name}" if depth == 0 else f"{where}.{name}[{index}]"
            _plan(type(item))(item, label)

    return check
