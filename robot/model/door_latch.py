"""The door latch rule the sim applies: engage and release the latch equality of the door world.

The door world holds its panel closed with the MuJoCo equality ``door_latch`` (door hinge fixed at
its closed angle), active at load. MuJoCo has no latch element, so each physics step the sim calls
``next_latch_engaged`` with the lever and hinge angles and writes the result to
``data.eq_active[door_latch]``. The release angle is in the world's custom numeric
``door_lever_release_angle_rad``. The panel's angle at reset is in ``door_initial_angle_rad``
(0: closed, latched); a door that starts open starts unlatched.
"""

from __future__ import annotations

import math

DOOR_HINGE_JOINT = "door_hinge"
DOOR_LEVER_JOINT = "door_lever_hinge"
DOOR_LATCH_EQUALITY = "door_latch"
DOOR_LEVER_RELEASE_ANGLE_NUMERIC = "door_lever_release_angle_rad"
DOOR_LEVER_RELEASE_ANGLE_RAD = 0.45
DOOR_OPEN_LIMIT_RAD = math.radians(100.0)
# the hinge angle a door world starts at (custom numeric); an open door starts unlatched
DOOR_INITIAL_ANGLE_NUMERIC = "door_initial_angle_rad"
DOOR_CLOSED_TOLERANCE_RAD = 0.02


def next_latch_engaged(
    engaged: bool,
    lever_angle_rad: float,
    door_angle_rad: float,
    release_angle_rad: float = DOOR_LEVER_RELEASE_ANGLE_RAD,
    closed_tolerance_rad: float = DOOR_CLOSED_TOLERANCE_RAD,
) -> bool:
    """Whether the latch holds the door after this step.

    Args:
        engaged: whether it held the door before this step.
        lever_angle_rad: lever angle, 0 at rest, positive pressed down [rad].
        door_angle_rad: hinge angle, 0 closed, positive open [rad].
        release_angle_rad: lever angle past which the bolt is withdrawn [rad].
        closed_tolerance_rad: hinge angle under which a returning door catches again [rad].

    Returns:
        True while latched.
    """
    if lever_angle_rad >= release_angle_rad:
        return False
    if engaged:
        return True
    # the bolt springs back out and catches only once the door is back in its frame
    return abs(door_angle_rad) <= closed_tolerance_rad
