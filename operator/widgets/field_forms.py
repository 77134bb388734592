"""How a field's value is shown in an input and read back, by its value type: pure, no UI."""

from __future__ import annotations

import json
from typing import Any

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.common_values import FRAME_NAME
from behaviors.values.scalar_types import Boolean, Choice, Integer, Number, Text
from behaviors.values.value_error import InvalidValueError

NODE_PICKER_FIELDS = ("executeAfterAction", "nodeToGoto")
"""Text fields that name a node of the tree (picked from the tree's nodes)."""


def form_of(spec: FieldSpec) -> str:
    """The input kind for a field: number, integer, boolean, choice, frame, node, text, json."""
    value_type = spec.value_type
    if spec.json_name in NODE_PICKER_FIELDS:
        return "node"
    if value_type is FRAME_NAME:
        return "frame"
    if isinstance(value_type, Choice):
        return "choice"
    if isinstance(value_type, Number):
        return "number"
    if isinstance(value_type, Integer):
        return "integer"
    if isinstance(value_type, Boolean):
        return "boolean"
    if isinstance(value_type, Text):
        return "text"
    return "json"


def label_of(spec: FieldSpec) -> str:
    """The field's label: its JSON name with the unit."""
    unit = getattr(spec.value_type, "unit", "") or getattr(
        getattr(spec.value_type, "element", None), "unit", ""
    )
    return f"{spec.json_name} [{unit}]" if unit else spec.json_name


def shown(spec: FieldSpec, value: Any) -> Any:
    """The value as its input holds it (JSON text for lists and records)."""
    if form_of(spec) == "json":
        return json.dumps(spec.value_type.to_json(value))
    if form_of(spec) == "number":
        return float(spec.value_type.to_json(value))
    return spec.value_type.to_json(value)


def parse(spec: FieldSpec, entered: Any) -> Any:
    """The field value of what the operator entered; raises InvalidValueError before sending."""
    if form_of(spec) == "json":
        try:
            entered = json.loads(entered)
        except json.JSONDecodeError as error:
            raise InvalidValueError(
                f"{spec.json_name}: not JSON ({error.msg} at character {error.pos}); "
                f"expected {spec.value_type.description}"
            ) from None
    try:
        return spec.value_type.validate(entered)
    except InvalidValueError as error:
        raise error.under(spec.json_name) from None
