"""The approach table frame: two capsules sweep forward from the pelvis to the table's edge.

Frame convention: origin on the ground below the middle of the table's near edge; x horizontal,
normal to the edge, pointing into the table (away from the robot); z up.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.scene.capsule_counter import count_in_vertical_capsules
from robot.scene.door_panel_estimate import frame_from_x

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class TableSearch:
    """The search's parameters (IHMC's ``BehaviorTreeSceneApproachTableExecutor`` values).

    Attributes:
        lateral_m: the two capsules are this far left and right of the pelvis [m].
        step_m: forward step [m].
        start_m: the first step's distance ahead of the pelvis [m].
        z_range_m: the capsules' segment spans these heights above the ground [m].
        radius_m: capsule radius [m].
    """

    lateral_m: float = 0.3
    step_m: float = 0.01
    start_m: float = 0.2
    z_range_m: tuple[float, float] = (0.55, 1.1)
    radius_m: float = 0.05


class ApproachTableEstimate(NamedTuple):
    """A table edge as perceived.

    Attributes:
        pose_in_world: the approach table frame.
        edge_distances_m: how far ahead of the pelvis each capsule met the table (left, right).
    """

    pose_in_world: pin.SE3
    edge_distances_m: tuple[float, float]


class TableNotFound(ValueError):
    """A capsule reached the search limit without meeting enough points."""


def estimate_approach_table(
    pelvis_z_up_in_world: pin.SE3,
    points_m: FloatArray,
    ground_z_m: float,
    point_threshold: int,
    search_limit_m: float,
    search: TableSearch = TableSearch(),
    backend: str = "torch",
) -> ApproachTableEstimate:
    """The table edge ahead of the pelvis.

    Args:
        pelvis_z_up_in_world: PelvisZUp: where the sweeps start and which way is ahead.
        points_m: N x 3 world points [m].
        ground_z_m: the ground's height [m].
        point_threshold: the fewest points in a capsule that count as the table [-].
        search_limit_m: the sweeps stop this far ahead [m].
        search: the search's parameters.
        backend: the capsule counter's.

    Raises:
        TableNotFound: a capsule met no table within the limit.
    """
    forward = pelvis_z_up_in_world.rotation[:, 0]
    left = pelvis_z_up_in_world.rotation[:, 1]
    origin = pelvis_z_up_in_world.translation
    distances = np.arange(search.start_m, search_limit_m + 1e-9, search.step_m)
    z_low, z_high = ground_z_m + search.z_range_m[0], ground_z_m + search.z_range_m[1]
    hits = []
    for side in (1.0, -1.0):
        base = origin + side * search.lateral_m * left
        centers = base[None, :2] + distances[:, None] * forward[None, :2]
        counts = count_in_vertical_capsules(
            points_m, centers, z_low, z_high, search.radius_m, backend
        )
        over = np.nonzero(counts >= point_threshold)[0]
        if len(over) == 0:
            raise TableNotFound(
                f"no table within {search_limit_m:g} m on the {'left' if side > 0 else 'right'}: "
                f"the most points in a capsule were {int(counts.max(initial=0))}, fewer than "
                f"{point_threshold}"
            )
        # the capsule first reaches the edge a radius early
        hits.append(float(distances[over[0]]) + search.radius_m)
    left_hit = origin + search.lateral_m * left + hits[0] * forward
    right_hit = origin - search.lateral_m * left + hits[1] * forward
    along_edge = left_hit - right_hit
    x_axis = np.array([along_edge[1], -along_edge[0], 0.0])
    x_axis /= np.linalg.norm(x_axis)
    if float(np.dot(x_axis, forward)) < 0.0:
        x_axis = -x_axis
    center = 0.5 * (left_hit + right_hit)
    center[2] = ground_z_m
    return ApproachTableEstimate(frame_from_x(center, x_axis), (hits[0], hits[1]))
