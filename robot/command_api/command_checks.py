"""Checks shared by the command handlers: counts, finiteness, waypoint times, sides and modes."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from robot.command_api.command_errors import CommandRejectedError, MalformedMessageError
from robot.command_api.lcm_conversions import check_finite
from robot.model.robot_description import SIDES

FloatArray = npt.NDArray[np.float64]


def sized(values: Sequence[Any], count: int, what: str) -> list[Any]:
    """The values, if there are exactly ``count`` of them."""
    if count < 0 or len(values) != count:
        raise MalformedMessageError(f"{what}: {len(values)} entries for a count of {count}")
    return list(values)


def matrix(rows: Sequence[Sequence[float]], count: int, width: int, what: str) -> FloatArray:
    """``count`` rows of ``width`` finite values."""
    rows = sized(rows, count, what)
    if any(len(row) != width for row in rows):
        raise MalformedMessageError(f"{what}: every waypoint needs {width} values")
    values = np.array(rows, dtype=float).reshape(count, width)
    check_finite(what, *values.ravel())
    return values


def waypoint_times(count: int, times_s: Sequence[float], what: str) -> tuple[float, ...]:
    """At least one waypoint time, non-negative and non-decreasing [s]."""
    values = sized(times_s, count, f"{what} waypoint times")
    if count == 0:
        raise CommandRejectedError(f"{what} trajectory has no waypoints")
    check_finite(f"{what} waypoint times", *values)
    if values[0] < 0.0 or any(b < a for a, b in zip(values, values[1:])):
        raise CommandRejectedError(f"{what} waypoint times must be non-negative and non-decreasing")
    return tuple(float(v) for v in values)


def is_override(execution_mode: int) -> bool:
    """True for OVERRIDE (0), False for QUEUE (1)."""
    if execution_mode not in (0, 1):
        raise CommandRejectedError(
            f"unknown execution mode {execution_mode}; known: OVERRIDE (0), QUEUE (1)"
        )
    return bool(execution_mode == 0)


def side_name(side: int, what: str) -> str:
    """LEFT or RIGHT of a message's side byte."""
    if side not in (0, 1):
        raise CommandRejectedError(f"unknown {what} side {side}; known: LEFT (0), RIGHT (1)")
    return SIDES[side]
