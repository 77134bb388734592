"""The door panel frame from the lever and panel detections, refined on the panel's points.

Frame convention (shared with the door behaviors, see ``behaviors/library/door``): origin at the
opening mechanism (the centre of the lever handle's axis); x horizontal, along the panel's face
from the lever toward the panel's centroid, i.e. toward the hinge (vertical hinge assumption);
z up; y = z × x.
The hinge side is the side of the panel the hinge is on as seen from where the robot looks
(``LEFT``: the panel extends from the lever to the robot's left); the lever is on the other side.

The lever detection's centroid is biased along the panel: its mask takes in the spindle and,
on a door swung toward the robot, part of the far face's handle seen past the free edge. With
the face fitted, the handle on the visible face is picked out of the cloud (it stands off the
face by a known depth): its points give the lever's depth, height and place along the panel,
and the depth and height move from the surface the camera sees onto the handle's axis.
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
# the face's direction is searched in these steps all around the lever [rad]
_SEARCH_STEP_RAD = math.radians(2.0)
# the visible handle: this far along the panel about the lever's centroid, this far in front of
# the face, and this far above and below the centroid [m]
_HANDLE_ALONG_M = 0.09
_HANDLE_ACROSS_M = (-0.09, -0.04)
_HANDLE_HEIGHT_M = 0.04
# fewer handle points leave the detection's centroid; a shorter extent along the panel means
# the handle (0.12 m between its end caps' centres, 0.024 m thick) is not all in view [-], [m]
_MIN_HANDLE_POINTS = 20
_MIN_HANDLE_EXTENT_M = 0.11
# the handle's centre from the surface of its pivot end's cap [m]
_HANDLE_HALF_M = 0.07
# the handle's radius: the camera sees the near half of its surface, whose points' mean lies
# pi/4 of the radius in front of its axis, toward the camera [m]
_HANDLE_RADIUS_M = 0.012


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
        # the centroids' line may miss the face: a door swung toward the robot and seen
        # edge-on shows little of its panel, whose centroid is then near the lever
        searched = _face_direction(relative, lever_m - np.asarray(viewpoint_m))
        if searched is not None:
            x_axis, normal = searched
        flat, direction = _face_fit(relative, x_axis, normal)
        if len(flat) >= _MIN_FACE_POINTS:
            x_axis = np.array([direction[0], direction[1], 0.0])
            x_axis /= np.linalg.norm(x_axis)
            refined = np.array([-x_axis[1], x_axis[0], 0.0])
            normal = refined if float(np.dot(refined, normal)) >= 0.0 else -refined
            face_offset = float(np.median(flat @ normal[:2]))
            face_points = len(flat)
            lever_m = _handle_center(relative, x_axis, normal, face_offset, lever_m, viewpoint_m)
    # seen from the viewer (looking along +normal), the robot's left is z × forward
    left = np.array([-normal[1], normal[0], 0.0])
    hinge_side = "LEFT" if float(np.dot(x_axis, left)) > 0.0 else "RIGHT"
    return DoorPanelEstimate(
        frame_from_x(lever_m, x_axis), hinge_side, normal, face_offset, face_points
    )


def _face_fit(
    relative: FloatArray, x_axis: FloatArray, normal: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """The panel face's inlier points (seen from above, relative to the lever) and direction."""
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
    return flat, direction


def _face_direction(
    relative: FloatArray, away: FloatArray
) -> tuple[FloatArray, FloatArray] | None:
    """The panel's x axis and away normal that put the most points on one face line.

    Every direction from the lever is tried; for each, the points along the panel's stretch
    (toward the hinge) are binned by their distance across it, and the fullest few neighbouring
    bins score it. The panel lies on one side of the lever only, so the score also tells which
    way the hinge is. None when no direction gathers ``_MIN_FACE_POINTS``.

    Args:
        relative: N x 3 cloud points minus the lever's centroid [m].
        away: from the viewpoint to the lever [m].
    """
    reach = np.hypot(relative[:, 0], relative[:, 1])
    flat = relative[
        (reach >= _ALONG_M[0])
        & (reach <= _ALONG_M[1])
        & (relative[:, 2] >= -_BELOW_M)
        & (relative[:, 2] <= _ABOVE_M)
    ][:, :2]
    bins = np.arange(_ACROSS_M[0], _ACROSS_M[1] + 1e-9, _INLIER_M / 4)
    best: tuple[int, FloatArray, FloatArray] | None = None
    for yaw in np.arange(-math.pi, math.pi, _SEARCH_STEP_RAD):
        x_axis = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        normal = np.array([-x_axis[1], x_axis[0], 0.0])
        if float(np.dot(normal, away)) < 0.0:
            normal = -normal
        along = flat @ x_axis[:2]
        across = flat @ normal[:2]
        counts, _ = np.histogram(across[(along >= _ALONG_M[0]) & (along <= _ALONG_M[1])], bins)
        score = int(np.convolve(counts, np.ones(4, dtype=int), "valid").max(initial=0))
        if best is None or score > best[0]:
            best = (score, x_axis, normal)
    if best is None or best[0] < _MIN_FACE_POINTS:
        return None
    return best[1], best[2]


def _handle_center(
    relative: FloatArray,
    x_axis: FloatArray,
    normal: FloatArray,
    face_m: float,
    lever_m: FloatArray,
    viewpoint_m: FloatArray,
) -> FloatArray:
    """The centre of the handle's axis on the visible face, or ``lever_m`` where too little shows.

    Its depth and height are its points' mean, moved away from the camera onto the axis (the
    points lie on the near half of its surface); its place along the panel the middle of their
    extent when the whole handle is in view, else a half length from its pivot end (the end
    toward the free edge, which the camera sees whenever it sees the handle). The points are
    looked for about the detection's centroid, then again about that place: a centroid pulled
    off along the panel would cut the handle's other end off.

    Args:
        relative: N x 3 cloud points minus ``lever_m`` [m].
        x_axis: along the panel toward the hinge.
        normal: the panel's away normal.
        face_m: the visible face behind the lever along ``normal`` [m].
        lever_m: the lever detection's centroid [m].
        viewpoint_m: where the camera is, in world [m].
    """
    along = relative @ x_axis
    across = relative @ normal - face_m
    beside = (
        (across >= _HANDLE_ACROSS_M[0])
        & (across <= _HANDLE_ACROSS_M[1])
        & (np.abs(relative[:, 2]) <= _HANDLE_HEIGHT_M)
    )
    middle = 0.0
    handle = beside & (np.abs(along) <= _HANDLE_ALONG_M)
    for _ in range(2):
        handle = beside & (np.abs(along - middle) <= _HANDLE_ALONG_M)
        if int(handle.sum()) < _MIN_HANDLE_POINTS:
            return lever_m
        low, high = float(along[handle].min()), float(along[handle].max())
        middle = 0.5 * (low + high) if high - low >= _MIN_HANDLE_EXTENT_M else low + _HANDLE_HALF_M
    points = relative[handle]
    surface_m = lever_m + (
        middle * x_axis
        + float(np.mean(across[handle]) + face_m) * normal
        + np.array([0.0, 0.0, float(np.mean(points[:, 2]))])
    )
    # the axis is across the handle from the camera: along the view ray less its part along x
    ray = surface_m - np.asarray(viewpoint_m, dtype=float)
    ray -= float(np.dot(ray, x_axis)) * x_axis
    return surface_m + (math.pi / 4.0) * _HANDLE_RADIUS_M * ray / float(np.linalg.norm(ray))
