"""What a leaf draws in the twin (its footsteps, its hand goal) and the shapes it is made of."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from operator_ui.twin.twin_pose import Marker

SOLE_HALF_SIZE_M = (0.11, 0.05, 0.006)
"""A footstep is drawn as a flat box the size of a sole [m]."""
PALM_HALF_SIZE_M = (0.045, 0.012, 0.05)
"""A hand goal is drawn as a thin box the size of a palm, with a white dot at its origin [m]."""
SIDE_RGB = {"LEFT": (1.0, 0.3, 0.3), "RIGHT": (0.3, 1.0, 0.35)}
"""Left red, right green (as RDX draws feet and hands)."""
DONE_RGBA = (0.55, 0.55, 0.55, 0.5)
"""A footstep the robot has taken."""
PREVIEW_ALPHA = 0.6
"""A leaf not executing draws what it would do, see-through."""
EXECUTING_ALPHA = 0.9


class TwinOverlay(NamedTuple):
    """A leaf's shapes in the twin, and what it says about them.

    Attributes:
        markers: footsteps (sole boxes) or a hand goal (a palm box and a dot).
        note: one line under the twin ("Walk ahead: preview of 6 steps ...").
        problem: why nothing could be drawn (a frame that does not resolve), else "".
    """

    markers: tuple[Marker, ...]
    note: str
    problem: str = ""


def sole_marker(
    sole_in_world: pin.SE3, rgba: tuple[float, float, float, float], label: str
) -> Marker:
    """A footstep: a flat box on the sole's pose, resting on it."""
    centre = sole_in_world.translation + sole_in_world.rotation @ [0.0, 0.0, SOLE_HALF_SIZE_M[2]]
    return Marker(
        (float(centre[0]), float(centre[1]), float(centre[2])),
        rgba,
        label,
        "box",
        SOLE_HALF_SIZE_M,
        tuple(float(value) for value in sole_in_world.rotation.ravel()),
    )


def planar_sole(x_m: float, y_m: float, z_m: float, yaw_deg: float) -> pin.SE3:
    """A sole pose on flat ground (a footstep record's position and heading)."""
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x_m, y_m, z_m]))


def palm_markers(palm_in_world: pin.SE3, side: str, alpha: float, label: str) -> tuple[Marker, ...]:
    """A hand goal: a palm-sized box in the side's colour and a white dot at the palm origin."""
    position = tuple(float(value) for value in palm_in_world.translation)
    rotation = tuple(float(value) for value in palm_in_world.rotation.ravel())
    return (
        Marker(position, (*SIDE_RGB[side], alpha), label, "box", PALM_HALF_SIZE_M, rotation),
        Marker(position, (1.0, 1.0, 1.0, alpha), f"{label} origin", "sphere", (0.015, 0.0, 0.0)),
    )
