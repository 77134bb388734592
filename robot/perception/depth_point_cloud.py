"""Depth image to point cloud in world, through the camera's intrinsics and pose at capture."""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin

FloatArray = np.ndarray


def depth_array(message: Any) -> FloatArray:
    """The depth of a ``depth_image_t`` in metres (0 where invalid), height x width."""
    if message.encoding == "32FC1":
        depth = np.frombuffer(bytes(message.data), dtype="<f4").astype(float)
    elif message.encoding == "16UC1":
        depth = np.frombuffer(bytes(message.data), dtype="<u2").astype(float) * message.depth_scale
    else:
        raise ValueError(f"unknown depth encoding {message.encoding!r}; known: 32FC1, 16UC1")
    if depth.size != message.width * message.height:
        raise ValueError(
            f"depth image has {depth.size} pixels for {message.width}x{message.height}"
        )
    return depth.reshape(message.height, message.width)


def camera_in_world(message: Any) -> pin.SE3:
    """The optical frame (x right, y down, z forward) in world at capture."""
    pose = message.camera_pose
    quaternion = pin.Quaternion(
        pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z
    )
    quaternion.normalize()
    return pin.SE3(
        quaternion.matrix(), np.array([pose.position.x, pose.position.y, pose.position.z])
    )


def points_in_world(message: Any, stride: int = 1) -> FloatArray:
    """Every valid pixel (every ``stride``-th in each direction) as a world point, N x 3 [m]."""
    depth = depth_array(message)[::stride, ::stride]
    rows, columns = np.nonzero(np.isfinite(depth) & (depth > 0))
    z_m = depth[rows, columns]
    intrinsics = message.intrinsics
    u = columns * stride
    v = rows * stride
    points_in_camera = np.stack(
        [
            (u - intrinsics.cx) / intrinsics.fx * z_m,
            (v - intrinsics.cy) / intrinsics.fy * z_m,
            z_m,
        ],
        axis=1,
    )
    camera = camera_in_world(message)
    return points_in_camera @ camera.rotation.T + camera.translation
