"""Depth image to point cloud in world, through the camera's intrinsics and a camera pose."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.perception.perception_errors import BadImageError

FloatArray = npt.NDArray[np.float64]

# the MJCF head_camera site (x forward, y left, z up) to the optical frame (x right, y down,
# z forward): columns are the optical axes in the site frame
SITE_TO_OPTICAL = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def depth_array(message: Any) -> FloatArray:
    """The depth of a ``depth_image_t`` in metres (0 where invalid), height x width.

    Raises:
        BadImageError: an unknown encoding, a pixel count that does not match the size, or NaN
            depth (a valid camera writes 0 where it has no depth).
    """
    if message.encoding == "32FC1":
        depth = np.frombuffer(bytes(message.data), dtype="<f4").astype(float)
    elif message.encoding == "16UC1":
        depth = np.frombuffer(bytes(message.data), dtype="<u2").astype(float) * message.depth_scale
    else:
        raise BadImageError(f"unknown depth encoding {message.encoding!r}; known: 32FC1, 16UC1")
    if depth.size != message.width * message.height:
        raise BadImageError(
            f"depth image has {depth.size} pixels for {message.width}x{message.height}"
        )
    nan_count = int(np.count_nonzero(np.isnan(depth)))
    if nan_count:
        raise BadImageError(
            f"depth image has {nan_count} NaN pixels; invalid depth must be written as 0"
        )
    return depth.reshape(message.height, message.width)


def camera_in_world(message: Any) -> pin.SE3:
    """The optical frame (x right, y down, z forward) in world at capture, as the message says.

    The simulator writes its true camera pose here; perception uses ``optical_in_world`` of the
    estimated head pose instead.
    """
    pose = message.camera_pose
    quaternion = pin.Quaternion(
        pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z
    )
    quaternion.normalize()
    return pin.SE3(
        quaternion.matrix(), np.array([pose.position.x, pose.position.y, pose.position.z])
    )


def optical_in_world(camera_site_in_world: pin.SE3) -> pin.SE3:
    """The optical frame of the head camera from the pose of its ``Camera`` robot frame."""
    return pin.SE3(
        camera_site_in_world.rotation @ SITE_TO_OPTICAL, camera_site_in_world.translation.copy()
    )


def pixel_points_in_camera(
    depth_m: FloatArray, intrinsics: Any, stride: int = 1
) -> tuple[npt.NDArray[np.intp], npt.NDArray[np.intp], FloatArray]:
    """Every valid pixel (every ``stride``-th each way) as a point in the optical frame.

    Returns:
        The rows, the columns (in full-image pixels) and the N x 3 points [m].
    """
    depth = depth_m[::stride, ::stride]
    rows, columns = np.nonzero(np.isfinite(depth) & (depth > 0))
    z_m = depth[rows, columns]
    rows, columns = rows * stride, columns * stride
    points = np.stack(
        [
            (columns - intrinsics.cx) / intrinsics.fx * z_m,
            (rows - intrinsics.cy) / intrinsics.fy * z_m,
            z_m,
        ],
        axis=1,
    )
    return rows, columns, points


def points_in_world(message: Any, stride: int = 1, camera: pin.SE3 | None = None) -> FloatArray:
    """Every valid pixel (every ``stride``-th in each direction) as a world point, N x 3 [m].

    Args:
        message: a ``depth_image_t``.
        stride: pixel step in each direction.
        camera: the optical frame in world; None takes the pose the message carries.
    """
    depth_m = depth_array(message)
    _, _, points_in_camera = pixel_points_in_camera(depth_m, message.intrinsics, stride)
    pose = camera_in_world(message) if camera is None else camera
    return points_in_camera @ pose.rotation.T + pose.translation
