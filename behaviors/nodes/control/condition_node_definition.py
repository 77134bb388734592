"""Condition: a test that gates or redirects execution without commanding motion."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import FRAME_NAME, LENGTH
from behaviors.values.number_list import NumberList
from behaviors.values.scalar_types import Choice, Integer


class ConditionNodeDefinition(ActionNodeDefinition):
    """Condition: a test that gates or redirects execution without commanding motion."""

    json_type = "ConditionNodeDefinition"
    wire_type_byte = 3
    stem = "condition_node"

    condition_type = FieldSpec(
        "conditionType",
        Choice("COUNTER", "PROXIMITY", "CONTAINMENT", "SUCCEED", "FAIL"),
        "PROXIMITY",
        "which test: a counter, frame-to-frame proximity, shape containment, or an "
        "explicit success or failure",
    )
    frame_name_a = FieldSpec(
        "frameNameA", FRAME_NAME, "", "the frame tested (proximity, containment)"
    )
    frame_name_b = FieldSpec(
        "frameNameB", FRAME_NAME, "", "the frame tested against; the shape's frame for containment"
    )
    max_distance = FieldSpec(
        "maxDistance", LENGTH, 0.5, "proximity succeeds when A is within this distance of B [m]"
    )
    counter_limit = FieldSpec(
        "counterLimit", Integer(minimum=0), 1, "a counter succeeds this many times, then fails"
    )
    shape_type = FieldSpec(
        "shapeType",
        Choice("BOX", "SPHERE", "CYLINDER"),
        "BOX",
        "the containment shape, centred on frame B",
    )
    shape_dimensions = FieldSpec(
        "shapeDimensions",
        NumberList("m", length=3),
        (0.5, 0.5, 0.5),
        "box size x, y, z; sphere radius first; cylinder radius and height first [m]",
    )
