"""The door world's fixed dimensions, and where its parts are in the door frame body.

The door world (``robot.model.worlds``) builds its frame, panel and lever from these numbers;
development aids that need the door's true geometry (the ground-truth behavior scene of the
door scenario) compute it here from the same numbers, so the two cannot drift apart.

The door frame body's x axis is the door's normal, pointing away from the robot's side when the
world is built (+x world at yaw 0); y is along the doorway, the robot's left positive.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

DOOR_HEIGHT_M = 2.05
FRAME_DEPTH_M = 0.12
POST_WIDTH_M = 0.10
PANEL_THICKNESS_M = 0.04
PANEL_GAP_M = 0.005
STOP_LIP_M = 0.015
LEVER_INSET_M = 0.07
"""The lever's pivot from the panel's free edge [m]."""
LEVER_LENGTH_M = 0.12
"""From the pivot toward the hinge [m]."""
LEVER_STANDOFF_M = 0.06
"""The lever arm's distance from the panel face [m]."""
HANDLE_FROM_PIVOT_M = 0.08
"""Where along the lever a hand takes it [m]."""


def hinge_sign(hinge: str) -> float:
    """+1 for a LEFT hinge (the robot's left, +y), -1 for RIGHT."""
    return 1.0 if hinge == "LEFT" else -1.0


def opening_sign(opening: str) -> float:
    """+1 for PUSH (the panel swings away from the robot, +x), -1 for PULL."""
    return 1.0 if opening == "PUSH" else -1.0


class DoorLayout(NamedTuple):
    """Points of a closed door in its frame body [m]; the panel body sits on the hinge axis.

    Attributes:
        hinge_in_frame: the hinge axis at floor height.
        panel_center_in_panel: the panel's centroid in the panel body.
        lever_pivot_in_panel: the lever body's origin in the panel body.
        handle_in_lever: where a hand takes the robot-side lever, in the lever body.
        panel_width_m: the panel's width.
    """

    hinge_in_frame: np.ndarray
    panel_center_in_panel: np.ndarray
    lever_pivot_in_panel: np.ndarray
    handle_in_lever: np.ndarray
    panel_width_m: float


def door_layout(hinge: str, opening: str, width_m: float, lever_height_m: float) -> DoorLayout:
    """Where the door's parts are for a hinge side, opening direction, width and lever height."""
    h, o = hinge_sign(hinge), opening_sign(opening)
    panel_width_m = width_m - 2 * PANEL_GAP_M
    hinge_x = o * FRAME_DEPTH_M / 2
    panel_cx = o * (FRAME_DEPTH_M / 2 - PANEL_THICKNESS_M / 2) - hinge_x
    reach_m = PANEL_THICKNESS_M / 2 + LEVER_STANDOFF_M
    return DoorLayout(
        hinge_in_frame=np.array([hinge_x, h * (width_m / 2 - PANEL_GAP_M), 0.0]),
        panel_center_in_panel=np.array([panel_cx, -h * panel_width_m / 2, DOOR_HEIGHT_M / 2]),
        lever_pivot_in_panel=np.array(
            [panel_cx, -h * (panel_width_m - LEVER_INSET_M), lever_height_m]
        ),
        handle_in_lever=np.array([-reach_m, h * HANDLE_FROM_PIVOT_M, 0.0]),
        panel_width_m=panel_width_m,
    )
