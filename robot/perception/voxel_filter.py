"""Voxel downsampling of a point cloud with open3d."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import open3d as o3d

FloatArray = npt.NDArray[np.float64]


def voxel_downsample(points_m: FloatArray, voxel_size_m: float) -> FloatArray:
    """One point per occupied voxel (the mean of its points), N x 3 [m].

    Args:
        points_m: N x 3 points [m].
        voxel_size_m: voxel edge; 0 or less returns the points unchanged [m].
    """
    if voxel_size_m <= 0.0 or len(points_m) == 0:
        return np.asarray(points_m, dtype=float)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points_m, dtype=float)))
    return np.asarray(cloud.voxel_down_sample(voxel_size_m).points)
