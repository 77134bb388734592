"""Reading the command messages into checked plain values, the same for every robot.

The whole-body controller and the kinematic robot differ in what they do with a command, not
in what a well-formed one is: these functions refuse what is malformed (``CommandRejectedError``
naming the field) and return what the command asks for.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import dexterous_hand_command_t, gripper_command_t, whole_body_trajectory_t
from robot.command_api.command_checks import (
    is_override,
    matrix,
    side_name,
    sized,
    waypoint_times,
)
from robot.command_api.command_errors import CommandRejectedError, OutOfReachError
from robot.command_api.command_limits import CommandLimits
from robot.command_api.lcm_conversions import check_finite, se3_from_pose
from robot.model.robot_description import RobotDescription
from robot.model.robot_frames import ROBOT_FRAME_NAMES

FloatArray = npt.NDArray[np.float64]

# the finger pads touch at zero slide: each finger's inner face is 1 cm from the palm's mid-plane
GRIPPER_CLOSED_APERTURE_M = 0.02


def trajectory_frame(frame_name: str, poses_in_world: Mapping[str, pin.SE3]) -> pin.SE3:
    """The world pose of a trajectory frame: ``world`` or a robot frame, in any spelling.

    Args:
        frame_name: e.g. ``world``, ``mid_feet``, ``Chest``.
        poses_in_world: the robot frames (``ROBOT_FRAME_NAMES``) now.
    """
    key = frame_name.replace("_", "").lower()
    if key == "world":
        return pin.SE3.Identity()
    aliases = {name.lower(): name for name in ROBOT_FRAME_NAMES}
    aliases["midfeet"] = "MidFeetZUp"
    if key not in aliases:
        known = ", ".join(["world", *ROBOT_FRAME_NAMES])
        raise CommandRejectedError(f"unknown trajectory frame {frame_name!r}; known: {known}")
    return pin.SE3(poses_in_world[aliases[key]])


class HandCommand(NamedTuple):
    """A dexterous hand command: MODE_POSITION or MODE_VELOCITY, six values each [rad, rad/s]."""

    mode: int
    positions: FloatArray
    velocities: FloatArray


def hand_command(message: dexterous_hand_command_t, description: RobotDescription) -> HandCommand:
    """The checked joint targets of a dexterous hand command."""
    side = side_name(message.side, "dexterous hand")
    if description.hand_type(side) != "ABILITY_HAND":
        raise CommandRejectedError(
            f"the {side} side carries {description.hand_type(side)}, not a dexterous hand"
        )
    positions = np.array(sized(message.positions, 6, "hand positions"), dtype=float)
    velocities = np.array(sized(message.velocities, 6, "hand velocities"), dtype=float)
    check_finite("hand positions", *positions)
    check_finite("hand velocities", *velocities)
    modes = (dexterous_hand_command_t.MODE_POSITION, dexterous_hand_command_t.MODE_VELOCITY)
    if message.mode not in modes:
        raise CommandRejectedError(
            f"unknown hand mode {message.mode}; known: MODE_POSITION, MODE_VELOCITY"
        )
    return HandCommand(int(message.mode), positions, velocities)


def gripper_slides(message: gripper_command_t, description: RobotDescription) -> FloatArray:
    """The gripper finger slides that give a command's aperture, within their limits [m]."""
    side = side_name(message.side, "gripper")
    if description.hand_type(side) != "EZ_GRIPPER":
        raise CommandRejectedError(
            f"the {side} side carries {description.hand_type(side)}, not a gripper"
        )
    check_finite("gripper aperture", message.aperture)
    check_finite("gripper force limit", message.force_limit)
    if message.aperture < 0.0 or message.force_limit < 0.0:
        raise CommandRejectedError("gripper aperture and force limit must not be negative")
    indices = list(description.joint_indices("right_gripper"))
    slide_m = 0.5 * (message.aperture - GRIPPER_CLOSED_APERTURE_M)
    lower = np.asarray(description.position_lower, dtype=float)[indices]
    upper = np.asarray(description.position_upper, dtype=float)[indices]
    return np.asarray(np.clip(np.full(len(indices), slide_m), lower, upper), dtype=float)


class WholeBodyCommand(NamedTuple):
    """A whole-body trajectory without its leg joints, which balance keeps on the feet.

    Attributes:
        override: OVERRIDE (else QUEUE).
        stop: no waypoints: stop the replay where it is.
        times_s: waypoint times [s].
        joint_indices: description indices of the replayed joints.
        positions: one row per waypoint, one column per replayed joint [rad].
        pelvis_poses: the pelvis per waypoint in the trajectory frame, or none.
    """

    override: bool
    stop: bool
    times_s: tuple[float, ...]
    joint_indices: tuple[int, ...]
    positions: FloatArray
    pelvis_poses: tuple[pin.SE3, ...]


def whole_body_command(
    message: whole_body_trajectory_t, description: RobotDescription
) -> WholeBodyCommand:
    """The checked contents of a whole-body trajectory."""
    names = sized(message.joint_names, message.num_joints, "whole-body joint names")
    for name in names:
        if name not in description.joint_names:
            raise CommandRejectedError(f"unknown joint {name!r} in the whole-body trajectory")
    override = is_override(message.execution_mode)
    if message.num_waypoints == 0:
        if not override:
            raise CommandRejectedError("a QUEUE whole-body trajectory needs waypoints")
        return WholeBodyCommand(True, True, (), (), np.zeros((0, 0)), ())
    times_s = waypoint_times(message.num_waypoints, message.time_s, "whole-body")
    positions = matrix(message.positions, message.num_waypoints, len(names), "whole-body")
    if message.num_pelvis_poses not in (0, message.num_waypoints):
        raise CommandRejectedError("whole-body num_pelvis_poses must be 0 or num_waypoints")
    pelvis_poses = tuple(
        se3_from_pose(pose, "whole-body pelvis pose")
        for pose in sized(message.pelvis_poses, message.num_pelvis_poses, "pelvis poses")
    )
    legs = set(description.joint_group("left_leg") + description.joint_group("right_leg"))
    columns = [i for i, name in enumerate(names) if name not in legs]
    indices = tuple(description.joint_index(names[i]) for i in columns)
    return WholeBodyCommand(override, False, times_s, indices, positions[:, columns], pelvis_poses)


def check_footstep_list(message: Any) -> bool:
    """Checks a footstep_list_t's own fields; True for OVERRIDE."""
    override = is_override(message.execution_mode)
    sized(message.footsteps, message.num_footsteps, "footsteps")
    check_finite(
        "footstep list durations",
        message.swing_duration_s,
        message.swing_height_m,
        message.transfer_duration_s,
        message.final_transfer_duration_s,
    )
    if message.transfer_duration_s < 0.0 or message.final_transfer_duration_s < 0.0:
        raise CommandRejectedError("transfer durations must not be negative")
    return override


class FootstepRequest(NamedTuple):
    """One footstep as sent; durations and heights <= 0 ask for the list's or the default.

    Attributes:
        side: LEFT or RIGHT.
        sole_pose: the sole in world at touchdown.
        swing_duration_s: [s].
        swing_height_m: [m].
    """

    side: str
    sole_pose: pin.SE3
    swing_duration_s: float
    swing_height_m: float


def footstep_request(footstep: Any, index: int) -> FootstepRequest:
    """The checked fields of the ``index``-th footstep_t of a list."""
    side = side_name(footstep.side, f"footstep {index}")
    pose = se3_from_pose(footstep.sole_pose, f"footstep {index} sole pose")
    check_finite(f"footstep {index} timing", footstep.swing_duration_s, footstep.swing_height_m)
    return FootstepRequest(
        side, pose, float(footstep.swing_duration_s), float(footstep.swing_height_m)
    )


def check_step_reach(pose: pin.SE3, other_sole: pin.SE3, what: str, limits: CommandLimits) -> None:
    """Refuses a sole pose the legs cannot reach from the other foot."""
    across_m = float(np.linalg.norm(pose.translation[:2] - other_sole.translation[:2]))
    rise_m = abs(float(pose.translation[2] - other_sole.translation[2]))
    if across_m > limits.step_max_distance_m or rise_m > limits.step_max_rise_m:
        raise OutOfReachError(
            f"{what} is out of reach of the other foot ({across_m:.2f} m across, "
            f"{rise_m:.2f} m up; limits {limits.step_max_distance_m} m, "
            f"{limits.step_max_rise_m} m)",
            "footsteps",
            pose,
        )
