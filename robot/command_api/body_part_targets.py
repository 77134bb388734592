"""What the body-part commands ask of the controller at one instant."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

FloatArray = npt.NDArray[np.float64]


class PoseTarget(NamedTuple):
    """A frame's desired pose and velocity (linear, angular) in world."""

    pose: pin.SE3
    velocity: FloatArray


class PalmAxisWeights(NamedTuple):
    """How much each axis of a hand pose counts, in the trajectory frame's axes.

    Attributes:
        frame_rotation: the trajectory frame's axes in world.
        position: per axis, a multiple of the controller's default; 0 leaves it free.
        orientation: per axis, the same for the rotation.
    """

    frame_rotation: FloatArray
    position: FloatArray
    orientation: FloatArray


class BodyPartTargets(NamedTuple):
    """The desired posture of everything but balance and walking.

    Attributes:
        joint_positions: every joint, description order; commanded or holding [rad, m].
        joint_velocities: every joint [rad/s, m/s].
        palms: side to the palm's target, only for sides under a hand pose command.
        palm_control_frames: side to the controlled frame in the palm frame.
        palm_axis_weights: side to the per-axis weights of its hand pose command.
        chest_orientation: the chest's desired rotation in world, or None to keep it upright
            over the pelvis's heading.
        spine_in_joint_space: the spine follows joint targets (a spine joint command or a
            whole-body trajectory), so no chest orientation is held.
        pelvis_offset: the pelvis relative to its standing pose over the mid-feet frame.
        lifted_foot: the side of a foot under a single-foot command, or None.
        lifted_foot_target: that foot's target, None while the weight moves off it.
        gripper_force_limit_n: the most the gripper may squeeze [N].
    """

    joint_positions: FloatArray
    joint_velocities: FloatArray
    palms: dict[str, PoseTarget]
    palm_control_frames: dict[str, pin.SE3]
    palm_axis_weights: dict[str, PalmAxisWeights]
    chest_orientation: FloatArray | None
    pelvis_offset: pin.SE3
    lifted_foot: str | None = None
    lifted_foot_target: PoseTarget | None = None
    gripper_force_limit_n: float = math.inf
    spine_in_joint_space: bool = False


def standing_targets(standing_posture: FloatArray) -> BodyPartTargets:
    """Targets holding the standing posture, nothing commanded."""
    posture = np.array(standing_posture, dtype=float)
    return BodyPartTargets(posture, np.zeros_like(posture), {}, {}, {}, None, pin.SE3.Identity())
