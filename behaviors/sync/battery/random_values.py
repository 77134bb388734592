"""Random valid values of every field value type, for randomized replication schedules."""

from __future__ import annotations

import random
import string
from typing import Any

from behaviors.values.number_list import NumberList
from behaviors.values.record import Record, RecordList
from behaviors.values.scalar_types import Boolean, Choice, Integer, Number, Text
from behaviors.values.value_type import ValueType

TEXT_ALPHABET = string.ascii_letters + string.digits + " _-/.é门→"


def random_value(value_type: ValueType, rng: random.Random) -> Any:
    """A valid random value of ``value_type``; raises TypeError for a type it does not know."""
    if isinstance(value_type, Choice):
        value: Any = rng.choice(value_type.options)
    elif isinstance(value_type, Text):
        value = "".join(rng.choice(TEXT_ALPHABET) for _ in range(rng.randint(0, 12)))
    elif isinstance(value_type, Boolean):
        value = rng.random() < 0.5
    elif isinstance(value_type, Integer):
        value = rng.randint(max(value_type.minimum, -1000), 1000)
    elif isinstance(value_type, Number):
        value = rng.choice([0.0, 1.0, rng.uniform(-100.0, 100.0), rng.uniform(-1e-3, 1e-3)])
        if value_type.minimum is not None:
            value = value_type.minimum + abs(value)
    elif isinstance(value_type, NumberList):
        size = value_type.length if value_type.length is not None else rng.randint(0, 5)
        value = [random_value(value_type.element, rng) for _ in range(size)]
    elif isinstance(value_type, Record):
        value = {spec.json_name: random_value(spec.value_type, rng) for spec in value_type.fields}
    elif isinstance(value_type, RecordList):
        value = [random_value(value_type.item, rng) for _ in range(rng.randint(0, 3))]
    else:
        raise TypeError(
            f"no random values for {type(value_type).__name__}; add them in "
            "behaviors/sync/battery/random_values.py"
        )
    return value_type.validate(value)
