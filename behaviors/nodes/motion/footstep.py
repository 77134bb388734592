"""The authored footstep of a manual walk."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.common_values import ANGLE, LENGTH, SIDE
from behaviors.values.record import Record

FOOTSTEP = Record(
    "authored_footstep_t",
    (
        FieldSpec("side", SIDE, "LEFT", "which foot steps"),
        FieldSpec("x", LENGTH, 0.0, "sole position along the walk's parent x axis [m]"),
        FieldSpec("y", LENGTH, 0.0, "sole position along the walk's parent y axis [m]"),
        FieldSpec("z", LENGTH, 0.0, "sole height in the walk's parent frame [m]"),
        FieldSpec("yawInDegrees", ANGLE, 0.0, "sole heading [deg]"),
    ),
)
"""One footstep: a side and a sole pose in the walk's parent frame."""
