"""What a node draws in the twin (footsteps, hand, foot, pelvis and chest goals, screw axes,
the frames it names) and the shapes it is made of."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from operator_ui.twin.twin_pose import Marker

from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame_tree import ReferenceFrameTree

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
AXIS_RGB = ((1.0, 0.2, 0.2), (0.2, 0.9, 0.2), (0.25, 0.45, 1.0))
"""A frame's x, y and z axes: red, green, blue."""
AXIS_LENGTH_M = 0.3
AXIS_WIDTH_M = 0.012
PELVIS_HALF_SIZE_M = (0.08, 0.14, 0.06)
"""A pelvis goal is drawn as a box about the pelvis's size [m]."""
SCREW_RGB = (1.0, 0.6, 0.1)
"""A screw motion's axis and the palm's path along it: orange."""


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


# an arrow points along its rotation's z axis: these turn z onto a frame's x, y and z axes
Z_ONTO_AXIS = (
    pin.rpy.rpyToMatrix(0.0, math.pi / 2, 0.0),
    pin.rpy.rpyToMatrix(-math.pi / 2, 0.0, 0.0),
    np.eye(3),
)


def arrow_marker(
    origin_in_world: np.ndarray,
    rotation_z_along: np.ndarray,
    rgb: tuple[float, float, float],
    alpha: float,
    label: str,
    length_m: float = AXIS_LENGTH_M,
) -> Marker:
    """An arrow from ``origin_in_world`` along the z axis of ``rotation_z_along``."""
    return Marker(
        (float(origin_in_world[0]), float(origin_in_world[1]), float(origin_in_world[2])),
        (*rgb, alpha),
        label,
        "arrow",
        (AXIS_WIDTH_M, AXIS_WIDTH_M, length_m),
        tuple(float(value) for value in np.asarray(rotation_z_along).ravel()),
    )


def frame_axes(pose_in_world: pin.SE3, label: str, alpha: float = 1.0) -> tuple[Marker, ...]:
    """A frame as three arrows from its origin along its x (red), y (green) and z (blue)."""
    return tuple(
        arrow_marker(
            pose_in_world.translation,
            pose_in_world.rotation @ onto,
            rgb,
            alpha,
            f"{label} {axis}",
        )
        for axis, onto, rgb in zip("xyz", Z_ONTO_AXIS, AXIS_RGB)
    )


def box_marker(
    pose_in_world: pin.SE3,
    half_size_m: tuple[float, float, float],
    rgba: tuple[float, float, float, float],
    label: str,
) -> Marker:
    """A box centred on a pose."""
    x, y, z = (float(value) for value in pose_in_world.translation)
    return Marker(
        (x, y, z),
        rgba,
        label,
        "box",
        half_size_m,
        tuple(float(value) for value in pose_in_world.rotation.ravel()),
    )


def leaf_alpha(is_executing: bool) -> float:
    """An executing leaf draws what it does, any other what it would do, see-through."""
    return EXECUTING_ALPHA if is_executing else PREVIEW_ALPHA


def goal_in_world(
    frames: ReferenceFrameTree, pose_record: Mapping[str, float], parent_frame_name: object
) -> pin.SE3:
    """A definition's POSE record in its parent frame, resolved in the live frames now, as the
    executor resolves it on trigger.

    Raises:
        UnknownFrameError: the parent frame is not a frame here (the message lists the known).
    """
    return frames.resolve(Pose3D.from_record(pose_record), str(parent_frame_name))


def where(pose_in_world: pin.SE3) -> str:
    """``(x, y, z) m in World`` of a pose, for notes."""
    x, y, z = (float(value) for value in pose_in_world.translation)
    return f"({x:.2f}, {y:.2f}, {z:.2f}) m in World"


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
