"""The newest world point cloud as scene actions see it."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt


class ScenePointCloud(NamedTuple):
    """A POINT_CLOUD, decoded.

    Attributes:
        time_s: robot time of the depth image it came from [s].
        points_m: N x 3 points in world [m].
    """

    time_s: float
    points_m: npt.NDArray[np.float64]


def from_message(message: Any) -> ScenePointCloud:
    """A ``point_cloud_t`` in world as a ScenePointCloud.

    Raises:
        ValueError: the cloud is not in world, or its coordinate arrays differ in length.
    """
    if message.frame_name not in ("world", "World"):
        raise ValueError(f"point cloud in frame {message.frame_name!r}; scene clouds are in world")
    x, y, z = (np.asarray(values, dtype=float) for values in (message.x, message.y, message.z))
    if not len(x) == len(y) == len(z) == message.num_points:
        raise ValueError("point cloud coordinate arrays differ in length")
    return ScenePointCloud(message.utime / 1e6, np.stack([x, y, z], axis=1))
