"""Value types shared by many node types: units, frames, poses, sides, log messages."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.values.record import Record, RecordList
from behaviors.values.scalar_types import Choice, Number, Text

LENGTH = Number("m", decimals=3)
ANGLE = Number("deg", decimals=2)
DURATION = Number("s", decimals=3, minimum=0.0)
RATIO = Number("", decimals=3)
FRAME_NAME = Text()
SIDE = Choice("LEFT", "RIGHT")

POSE = Record(
    "authored_pose_t",
    (
        FieldSpec("x", LENGTH, 0.0, "position along the parent frame's x axis [m]"),
        FieldSpec("y", LENGTH, 0.0, "position along the parent frame's y axis [m]"),
        FieldSpec("z", LENGTH, 0.0, "position along the parent frame's z axis [m]"),
        FieldSpec("yawInDegrees", ANGLE, 0.0, "rotation about z [deg], applied first"),
        FieldSpec("pitchInDegrees", ANGLE, 0.0, "rotation about the new y [deg]"),
        FieldSpec("rollInDegrees", ANGLE, 0.0, "rotation about the new x [deg], applied last"),
    ),
)
"""A pose relative to a named parent frame (the frame name is a field of its own)."""

LOG_MESSAGE = Record(
    "log_message_t",
    (
        FieldSpec("level", Choice("DEBUG", "INFO", "WARN", "ERROR"), "INFO", "severity"),
        FieldSpec("message", Text(), "", "what happened"),
        FieldSpec("timeS", Number("s", decimals=3), 0.0, "robot time of the message [s]"),
    ),
)
LOG_MESSAGES = RecordList(LOG_MESSAGE)
