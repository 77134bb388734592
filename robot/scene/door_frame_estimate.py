"""The door frame from the door panel and the point cloud: latch post, hinge, angle, door type.

Frame convention (shared with the door behaviors, see ``behaviors/library/door``): origin on the
ground at the hinge axis; x horizontal, normal to the closed panel, pointing through the doorway
away from the side the robot approaches from; z up; y = z × x. So for a door hinged on the
robot's left the doorway's centre is at y ≈ -0.45 m, for one hinged on its right at y ≈ +0.45 m.
The open angle is the panel's yaw about the hinge axis from closed, counter-clockwise positive
seen from above: a left-hinged door opens positive when pushed, a right-hinged one negative.

The search (after IHMC's ``BehaviorTreeSceneDoorFrameExecutor``): a nominal hinge a fixed
distance along the panel from the lever; a vertical capsule swept in yaw about it at the
latch post's radius counts the cloud's points (the panel's own points removed) and the best
yaw is the latch-side post, which does not move when the door opens. When the door's header
(the frame's top beam) is in view, a line fitted to it gives the closed panel's direction more
precisely than the post's few points, and it stands in for a post that a door swung toward
the robot hides (a post found off the header's line is taken for something else). An open door
(beyond ``decide_angle_deg``) is push or pull by the sign of its angle; a closed one by a recess
capsule: a push door's panel sits behind the frame's face, a pull door's is flush with it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.scene.capsule_counter import count_in_vertical_capsules
from robot.scene.door_panel_estimate import DoorPanelEstimate, frame_from_x
from robot.scene.yaw_capsule_sweep import count_in_yaw_swept_capsules

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class DoorModel:
    """The nominal door the search assumes, and the search's own parameters.

    Attributes:
        hinge_along_panel_m: hinge axis from the lever's centroid along the panel [m].
        free_edge_from_lever_m: the panel's free edge from the lever's centroid, away from
            the hinge; the edge's face and the strip of panel before it are not the post [m].
        panel_thickness_m: the hinge axis lies on the panel face the door opens toward [m].
        post_radius_m: latch post centre from the hinge axis [m].
        post_face_depth_m: the latch post's visible face from the hinge axis across the
            doorway, toward the approach side, for a push door (a pull door's is flush) [m].
        sweep_step_rad: yaw step of the sweep [rad].
        sweep_limit_rad: the sweep covers ± this from the panel's direction [rad].
        capsule_half_height_m: the capsule's segment spans ± this about the lever's height [m].
        capsule_radius_m: [m].
        recess_depth_m: the recess capsule's centre behind the latch post's visible face [m].
        recess_radius_m: [m].
        decide_angle_deg: beyond this the open angle's sign decides push or pull [deg].
        default_face_offset_m: the panel face behind the lever when no face was fitted [m].
        header_heights_m: the door header's face spans these heights above the ground [m].
        header_reach_m: header points are looked for this far from the hinge [m].
        header_min_points: fewer header points are no header [-].
        header_agreement_deg: a latch post further than this off the header's line is not the
            post (a door swung toward the robot hides it) [deg].
        intersect_angle_deg: beyond this open angle the hinge is where the panel's line meets
            the header's, not a fixed offset from the lever [deg].
        hinge_post_reach_m: the hinge-side post's face is looked for between these distances
            from the hinge, beyond it from the panel [m].
        hinge_post_heights_m: ... and between these heights above the ground [m].
        hinge_post_min_points: fewer points are no hinge-side post face [-].
    """

    hinge_along_panel_m: float = 0.755
    free_edge_from_lever_m: float = 0.145
    panel_thickness_m: float = 0.04
    post_radius_m: float = 0.945
    post_face_depth_m: float = 0.12
    sweep_step_rad: float = math.pi / 96.0
    sweep_limit_rad: float = math.pi / 2.0
    capsule_half_height_m: float = 0.3
    capsule_radius_m: float = 0.07
    recess_depth_m: float = 0.08
    recess_radius_m: float = 0.03
    decide_angle_deg: float = 7.0
    default_face_offset_m: float = 0.06
    header_heights_m: tuple[float, float] = (2.07, 2.14)
    header_reach_m: float = 1.3
    header_min_points: int = 80
    header_agreement_deg: float = 15.0
    intersect_angle_deg: float = 20.0
    hinge_post_reach_m: tuple[float, float] = (0.02, 0.13)
    hinge_post_heights_m: tuple[float, float] = (0.3, 1.9)
    hinge_post_min_points: int = 200


class DoorFrameEstimate(NamedTuple):
    """A door frame as perceived.

    Attributes:
        pose_in_world: the door frame (origin at the hinge on the ground).
        door_type: ``LEFT_PUSH``, ``LEFT_PULL``, ``RIGHT_PUSH`` or ``RIGHT_PULL``.
        hinge_side: ``LEFT`` or ``RIGHT``.
        open_angle_deg: signed open angle [deg].
        post_points: points in the best sweep capsule [-].
        recess_points: points in the recess capsule, or -1 when the angle decided [-].
    """

    pose_in_world: pin.SE3
    door_type: str
    hinge_side: str
    open_angle_deg: float
    post_points: int
    recess_points: int


class LatchPostNotFound(ValueError):
    """No sweep capsule held enough points: the latch post is not in the cloud."""


def _rotate_z(vector: FloatArray, angle_rad: float) -> FloatArray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([c * vector[0] - s * vector[1], s * vector[0] + c * vector[1], 0.0])


def _signed_angle(from_vector: FloatArray, to_vector: FloatArray) -> float:
    cross = from_vector[0] * to_vector[1] - from_vector[1] * to_vector[0]
    return math.atan2(float(cross), float(np.dot(from_vector[:2], to_vector[:2])))


def _away_normal(closed_direction: FloatArray, away: FloatArray) -> FloatArray:
    # the doorway's x: normal to the closed panel, pointing away from the approach side
    x_frame = np.array([-closed_direction[1], closed_direction[0], 0.0])
    return x_frame if float(np.dot(x_frame[:2], away[:2])) >= 0.0 else -x_frame


def estimate_door_frame(
    panel: DoorPanelEstimate,
    points_m: FloatArray,
    viewpoint_m: FloatArray,
    ground_z_m: float,
    point_threshold: int,
    model: DoorModel = DoorModel(),
    backend: str = "torch",
) -> DoorFrameEstimate:
    """The door frame of a perceived door panel.

    Args:
        panel: the door panel (its frame, away normal and face).
        points_m: N x 3 world points [m].
        viewpoint_m: where the camera is, on the approach side, in world [m].
        ground_z_m: the ground's height [m].
        point_threshold: the fewest points in the best capsule that count as the post [-].
        model: the nominal door and the search parameters.
        backend: the capsule counter's, ``torch`` or ``numpy``.

    Raises:
        LatchPostNotFound: no capsule reached ``point_threshold``.
    """
    lever = panel.pose_in_world.translation
    x_panel = panel.pose_in_world.rotation[:, 0]
    normal = panel.away_normal
    face = panel.face_offset_m if panel.face_offset_m is not None else model.default_face_offset_m
    hinge_on_face = lever + model.hinge_along_panel_m * x_panel + face * normal
    pivot = hinge_on_face + 0.5 * model.panel_thickness_m * normal
    points = np.asarray(points_m, dtype=float)
    relative = points - lever
    # the panel's face and its free edge (its thickness) are not the post: on a door swung
    # toward the robot the edge faces it, and the post behind is hidden
    across = relative @ normal - face
    along = relative @ x_panel
    on_panel = (
        (across > -0.03)
        & (across < model.panel_thickness_m + 0.03)
        & (along > -model.free_edge_from_lever_m)
        & (along < model.hinge_along_panel_m + 0.1)
    )
    points = points[~on_panel]

    steps = int(round(model.sweep_limit_rad / model.sweep_step_rad))
    toward_latch = -x_panel
    z_low = float(lever[2]) - model.capsule_half_height_m
    z_high = float(lever[2]) + model.capsule_half_height_m
    counts = count_in_yaw_swept_capsules(
        points,
        pivot[:2],
        model.post_radius_m,
        math.atan2(toward_latch[1], toward_latch[0]) - steps * model.sweep_step_rad,
        model.sweep_step_rad,
        2 * steps + 1,
        z_low,
        z_high,
        model.capsule_radius_m,
        backend,
    )
    best = int(np.argmax(counts))
    best_direction = _rotate_z(toward_latch, (best - steps) * model.sweep_step_rad)
    found_post = bool(counts[best] >= point_threshold)
    header_line = _header_line(points, pivot, ground_z_m, model)
    if header_line is None and not found_post:
        # a door swung toward the robot hides the latch post; the hinge-side post beside the
        # hinge stays in view, and its face is the frame's face, as the header's is
        header_line = _hinge_post_line(
            np.asarray(points_m, dtype=float), pivot, x_panel, ground_z_m, model
        )
    header = None if header_line is None else header_line[1]
    if header is not None and float(np.dot(header, toward_latch)) < 0.0:
        header = -header
    if (
        found_post
        and header is not None
        and abs(_signed_angle(header, best_direction)) > math.radians(model.header_agreement_deg)
    ):
        found_post = False  # what the sweep found is off the doorway's line: not the post
    use_header = header is not None
    if not found_post and header is None:
        raise LatchPostNotFound(
            f"no latch post: the best of {len(counts)} capsules held {int(counts[best])} points, "
            f"fewer than the threshold {point_threshold}, and neither the door header nor the "
            "hinge-side post in view"
        )
    closed_direction = header if use_header and header is not None else best_direction
    away = pivot - np.asarray(viewpoint_m, dtype=float)
    x_frame = _away_normal(closed_direction, away)
    open_angle = _signed_angle(closed_direction, toward_latch)

    center = pivot[:2] + model.post_radius_m * best_direction[:2]
    horizontal = points[:, :2] - center
    in_post = (np.einsum("ij,ij->i", horizontal, horizontal) <= model.capsule_radius_m**2) & (
        (points[:, 2] >= z_low) & (points[:, 2] <= z_high)
    )
    post_points = points[in_post] if found_post else points[:0]
    recess_points = -1
    closed = abs(math.degrees(open_angle)) <= model.decide_angle_deg
    if closed and not len(post_points):
        raise LatchPostNotFound(
            "the door looks closed but its latch post is hidden: the recess check needs it"
        )
    if not closed:
        free_end_motion = toward_latch - closed_direction
        push = float(np.dot(free_end_motion, x_frame)) > 0.0
    else:
        post_face = float(np.percentile((post_points - pivot) @ x_frame, 10))
        recess_center = (
            pivot
            + 0.55 * model.post_radius_m * closed_direction
            + (post_face + model.recess_depth_m) * x_frame
        )
        recess_points = int(
            count_in_vertical_capsules(
                np.asarray(points_m, dtype=float),
                recess_center[None, :2],
                z_low,
                z_high,
                model.recess_radius_m,
                backend,
            )[0]
        )
        push = recess_points >= point_threshold / 2

    # which panel face the robot sees: the one that faced it when closed, or (a door swung
    # far toward it) the other; the hinge axis lies on the face the door opens toward
    sees_near_face = float(np.dot(-normal, _rotate_z(-x_frame, open_angle))) > 0.0
    behind_face = model.panel_thickness_m if push == sees_near_face else 0.0
    hinge = hinge_on_face + behind_face * normal

    if use_header and header is not None and header_line is not None:
        if abs(math.degrees(open_angle)) > model.intersect_angle_deg and panel.face_points:
            # the hinge axis is where the panel's opening face meets the doorway's hinge line
            # (the frame's face the door opens toward): no lever offset needed, and the lever
            # of a door swung wide is seen edge-on, both handles at once
            face_line = hinge_on_face + behind_face * normal
            hinge_line = header_line[0] + (model.post_face_depth_m if push else 0.0) * x_frame
            matrix = np.array([[x_panel[0], -header[0]], [x_panel[1], -header[1]]])
            along, _ = np.linalg.solve(matrix, (hinge_line - face_line)[:2])
            hinge = face_line + along * x_panel
        return _result(hinge, header, away, toward_latch, push, ground_z_m, counts[best], -1)
    # the closed direction from the true hinge to the post's visible face, corrected for how far
    # that face stands toward the approach side
    face_depth = model.post_face_depth_m if push else 0.0
    post_center = post_points[:, :2].mean(axis=0) if len(post_points) else center
    to_post = post_center - hinge[:2]
    correction = math.atan2(face_depth, model.post_radius_m)
    sign = 1.0 if float(np.cross(np.append(to_post, 0.0), x_frame)[2]) > 0.0 else -1.0
    closed_direction = _rotate_z(np.append(to_post, 0.0), sign * correction)
    closed_direction /= np.linalg.norm(closed_direction)
    return _result(
        hinge, closed_direction, away, toward_latch, push, ground_z_m, counts[best], recess_points
    )


def _result(
    hinge: FloatArray,
    closed_direction: FloatArray,
    away: FloatArray,
    toward_latch: FloatArray,
    push: bool,
    ground_z_m: float,
    post_points: int,
    recess_points: int,
) -> DoorFrameEstimate:
    x_frame = _away_normal(closed_direction, away)
    open_angle = _signed_angle(closed_direction, toward_latch)
    left = np.array([-x_frame[1], x_frame[0], 0.0])
    hinge_side = "RIGHT" if float(np.dot(closed_direction, left)) > 0.0 else "LEFT"
    door_type = f"{hinge_side}_{'PUSH' if push else 'PULL'}"
    origin = np.array([hinge[0], hinge[1], ground_z_m])
    return DoorFrameEstimate(
        frame_from_x(origin, x_frame),
        door_type,
        hinge_side,
        math.degrees(open_angle),
        int(post_points),
        recess_points,
    )


def _header_line(
    points: FloatArray, pivot: FloatArray, ground_z_m: float, model: DoorModel
) -> tuple[FloatArray, FloatArray] | None:
    """The door header's front face seen from above: a point on it and its direction, or None."""
    low, high = model.header_heights_m
    relative = points - pivot
    near = (
        (points[:, 2] >= ground_z_m + low)
        & (points[:, 2] <= ground_z_m + high)
        & (np.hypot(relative[:, 0], relative[:, 1]) <= model.header_reach_m)
    )
    return _line(relative[near][:, :2], pivot, model.header_min_points, 0.03, 0.2)


def _hinge_post_line(
    points: FloatArray, pivot: FloatArray, x_panel: FloatArray, ground_z_m: float, model: DoorModel
) -> tuple[FloatArray, FloatArray] | None:
    """The hinge-side post's face seen from above: a point on it and its direction, or None.

    The face starts at the hinge and runs away from the doorway: the points beside the hinge,
    on the side away from the panel, that one line holds.
    """
    low, high = model.hinge_post_heights_m
    relative = points - pivot
    reach = np.hypot(relative[:, 0], relative[:, 1])
    near = (
        (reach >= model.hinge_post_reach_m[0])
        & (reach <= model.hinge_post_reach_m[1])
        & (relative[:, :2] @ x_panel[:2] > 0.01)
        & (points[:, 2] >= ground_z_m + low)
        & (points[:, 2] <= ground_z_m + high)
    )
    # the post's face is 0.1 m wide: its points spread less along it than the header's
    return _line(relative[near][:, :2], pivot, model.hinge_post_min_points, 0.01, 0.25)


def _line(
    flat: FloatArray, pivot: FloatArray, min_points: int, inlier_m: float, max_spread: float
) -> tuple[FloatArray, FloatArray] | None:
    """A line fitted to points seen from above (relative to ``pivot``), outliers dropped.

    Returns a point on it and its direction, or None with fewer than ``min_points`` inliers or
    a spread across it over ``max_spread`` of the spread along it.
    """
    for _ in range(3):
        if len(flat) < min_points:
            return None
        center = flat.mean(axis=0)
        _, singular, vt = np.linalg.svd(flat - center, full_matrices=False)
        residual = (flat - center) @ np.array([-vt[0][1], vt[0][0]])
        flat = flat[np.abs(residual) < inlier_m]
    if len(flat) < min_points or singular[1] > max_spread * singular[0]:
        return None
    center = flat.mean(axis=0) + pivot[:2]
    return np.array([center[0], center[1], 0.0]), np.array([vt[0][0], vt[0][1], 0.0])
