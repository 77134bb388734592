"""Status fields of actions that track a pose: position and orientation error."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.common_values import ANGLE, LENGTH


class PoseTrackingStatus:
    """Mixed into the states of actions that move a body to a pose; written by the robot."""

    position_error = StatusSpec(
        "positionError", LENGTH, 0.0, "distance from the desired position [m]"
    )
    orientation_error = StatusSpec(
        "orientationError", ANGLE, 0.0, "angle from the desired orientation [deg]"
    )
