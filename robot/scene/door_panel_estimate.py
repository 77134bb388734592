"""The door panel frame from the lever and panel detections, refined on the panel's points.

Frame convention (shared with the door behaviors, see ``behaviors/library/door``): origin at the
opening mechanism (the lever's centroid); x horizontal, along the panel's face from the lever
toward the panel's centroid, i.e. toward the hinge (vertical hinge assumption); z up; y = z × x.
The hinge side is the side of the panel the hinge is on as seen from where the robot looks
(``LEFT``: the panel extends from the lever to the robot's left); the lever is on the other side.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

FloatArray = npt.NDArray[np.float64]

# the panel's points are searched this far along it from the lever, clear of the lever itself
# and of the hinge-side post [m]
_ALONG_M = (0.12, 0.70)
# ... and this far across its face, toward the viewer (negative) and away [m]
_ACROSS_M = (-0.05, 0.20)
_BELOW_M, _ABOVE_M = 0.6, 0.8
_INLIER_M = 0.02
_MIN_FACE_POINTS = 60


class DoorPanelEstimate(NamedTuple):
    """A door panel as perceived.

    Attributes:
        pose_in_world: the door panel frame.
        hinge_side: ``LEFT`` or ``RIGHT``, seen from the viewpoint.
        away_normal: horizontal unit normal of the panel pointing away from the viewer.
        face_offset_m: the panel's visible face behind the lever along ``away_normal``; None
            when too few panel points were found [m].
        face_points: the panel points the face was fitted on.
    """

    pose_in_world: pin.SE3
    hinge_side: str
    away_normal: FloatArray
    face_offset_m: float | None
    face_points: int


def _horizontal_unit(vector: FloatArray) -> FloatArray:
    flat = np.array([vector[0], vector[1], 0.0])
    length = float(np.linalg.norm(flat))
    if length < 1e-6:
        raise ValueError("the two points are vertically aligned; no horizontal direction")
    return flat / length


def frame_from_x(origin_m: FloatArray, x_axis: FloatArray) -> pin.SE3:
    """A z-up frame at ``origin_m`` whose x axis is the horizontal ``x_axis``."""
    yaw = math.atan2(float(x_axis[1]), float(x_axis[0]))
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), np.asarray(origin_m, dtype=float).copy())


def estimate_door_panel(
    lever_m: FloatArray,
    panel_m: FloatArray,
    viewpoint_m: FloatArray,
    points_m: FloatArray | None = None,
) -> DoorPanelEstimate:
    """The door panel frame from the lever and panel centroids, seen from ``viewpoint_m``.

    The lever→panel-centroid line gives the panel's direction; with a cloud, a line fitted to
    the panel face's points (seen from above) replaces it (``refine_door_panel``), since the
    lever stands a few centimetres proud of the face and would tilt the line.

    Args:
        lever_m: the lever's centroid in world [m].
        panel_m: the panel's centroid in world [m].
        viewpoint_m: where the camera is, in world [m].
        points_m: N x 3 world points, or None [m].

    Raises:
        ValueError: lever and panel centroid are vertically aligned.
    """
    lever_m = np.asarray(lever_m, dtype=float)
    x_axis = _horizontal_unit(np.asarray(panel_m) - lever_m)
    return refine_door_panel(frame_from_x(lever_m, x_axis), viewpoint_m, points_m)


def refine_door_panel(
    pose_in_world: pin.SE3, viewpoint_m: FloatArray, points_m: FloatArray | None = None
) -> DoorPanelEstimate:
    """A door panel frame's face fitted on the cloud, its away normal and its hinge side.

    Args:
        pose_in_world: a door panel frame (origin at the lever, x along the panel).
        viewpoint_m: where the camera is, in world [m].
        points_m: N x 3 world points, or None: the frame is kept as it is [m].
    """
    lever_m = pose_in_world.translation
    x_axis = _horizontal_unit(pose_in_world.rotation[:, 0])
    normal = np.array([-x_axis[1], x_axis[0], 0.0])
    if float(np.dot(normal, lever_m - np.asarray(viewpoint_m))) < 0.0:
        normal = -normal
    face_offset: float | None = None
    face_points = 0
    if points_m is not None and len(points_m):
        relative = np.asarray(points_m) - lever_m
        along = relative @ x_axis
        across = relative @ normal
        near = (
            (along >= _ALONG_M[0])
            & (along <= _ALONG_M[1])
            & (across >= _ACROSS_M[0])
            & (across <= _ACROSS_M[1])
            & (relative[:, 2] >= -_BELOW_M)
            & (relative[:, 2] <= _ABOVE_M)
        )
        flat = relative[near][:, :2]
        direction = x_axis[:2]
        for _ in range(3):
            if len(flat) < _MIN_FACE_POINTS:
                break
            center = flat.mean(axis=0)
            _, _, vt = np.linalg.svd(flat - center, full_matrices=False)
            direction = vt[0] if float(np.dot(vt[0], x_axis[:2])) >= 0.0 else -vt[0]
            across_fit = (flat - center) @ np.array([-direction[1], direction[0]])
            flat = flat[np.abs(across_fit) < _INLIER_M]
        if len(flat) >= _MIN_FACE_POINTS:
            x_axis = np.array([direction[0], direction[1], 0.0])
            x_axis /= np.linalg.norm(x_axis)
            refined = np.array([-x_axis[1], x_axis[0], 0.0])
            normal = refined if float(np.dot(refined, normal)) >= 0.0 else -refined
            face_offset = float(np.median(flat @ normal[:2]))
            face_points = len(flat)
    # seen from the viewer (looking along +normal), the robot's left is z × forward
    left = np.array([-normal[1], normal[0], 0.0])
    hinge_side = "LEFT" if float(np.dot(x_axis, left)) > 0.0 else "RIGHT"
    return DoorPanelEstimate(
        frame_from_x(lever_m, x_axis), hinge_side, normal, face_offset, face_points
    )
