"""An instance mask and the depth image to its box, 3D centroid and point count."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

# points whose depth is further from the instance's median depth than this many median
# absolute deviations (scaled to a standard deviation), or than the floor where that is less,
# are background seen through the mask's edge, not the object. Median and deviation hold where
# a mean and standard deviation do not: a lever seen nearly end-on is 9 pixels, of which a
# learned mask's edge puts 3 on a wall 4 m behind it, and those 3 pull the mean and the
# deviation so far that every point is within 2 standard deviations [-], [m]
OUTLIER_DEVIATIONS = 3.0
_DEVIATION_SCALE = 1.4826
OUTLIER_FLOOR_M = 0.05


class InstanceGeometry(NamedTuple):
    """Where an instance is.

    Attributes:
        box_px: x_min, y_min, x_max, y_max in image coordinates [px].
        centroid_in_world_m: mean of its inlier depth points, or None without valid depth [m].
        num_points: the inlier depth points behind the centroid [-].
    """

    box_px: tuple[float, float, float, float]
    centroid_in_world_m: npt.NDArray[np.float64] | None
    num_points: int


def instance_geometry(
    mask: npt.NDArray[np.bool_],
    depth_m: npt.NDArray[np.float64],
    intrinsics: Any,
    camera_in_world: pin.SE3,
) -> InstanceGeometry:
    """The box of a mask and the world centroid of the valid depth inside it (outliers removed).

    Args:
        mask: height x width, True on the instance.
        depth_m: height x width depth, 0 where invalid [m].
        intrinsics: fx, fy, cx, cy [px].
        camera_in_world: the optical frame in world.
    """
    rows, columns = np.nonzero(mask)
    box = (
        float(columns.min()),
        float(rows.min()),
        float(columns.max() + 1),
        float(rows.max() + 1),
    )
    z_m = depth_m[rows, columns]
    valid = np.isfinite(z_m) & (z_m > 0.0)
    rows, columns, z_m = rows[valid], columns[valid], z_m[valid]
    if len(z_m) == 0:
        return InstanceGeometry(box, None, 0)
    offset_m = np.abs(z_m - np.median(z_m))
    band_m = max(
        OUTLIER_DEVIATIONS * _DEVIATION_SCALE * float(np.median(offset_m)), OUTLIER_FLOOR_M
    )
    inlier = offset_m <= band_m
    rows, columns, z_m = rows[inlier], columns[inlier], z_m[inlier]
    points = np.stack(
        [
            (columns - intrinsics.cx) / intrinsics.fx * z_m,
            (rows - intrinsics.cy) / intrinsics.fy * z_m,
            z_m,
        ],
        axis=1,
    )
    centroid_in_camera = points.mean(axis=0)
    centroid = camera_in_world.rotation @ centroid_in_camera + camera_in_world.translation
    return InstanceGeometry(box, centroid, len(z_m))
