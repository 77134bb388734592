"""A rigid motion along a screw: rotation about and travel along an axis frame's x axis."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


def screw_motion(
    axis_in_world: pin.SE3, translation_m: float, rotation_rad: float, fraction: float
) -> pin.SE3:
    """The rigid motion ``fraction`` of the way along a screw about the axis frame's x axis.

    Applied on the left of a pose in world (``screw_motion(...) * palm_in_world``), it carries
    the pose that far along the screw: the screw primitive's executor sends these waypoints,
    and the operator app previews the same path.
    """
    along = pin.SE3(
        pin.rpy.rpyToMatrix(fraction * rotation_rad, 0.0, 0.0),
        np.array([fraction * translation_m, 0.0, 0.0]),
    )
    return axis_in_world * along * axis_in_world.inverse()
