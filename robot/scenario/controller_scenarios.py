"""Scenarios of the whole-body controller: what each commands, and how ground truth judges it.

Every scenario here runs the lockstep sim, the estimator and ``bin/controller``. At
``command_time_s`` of robot time the harness builds the scenario's commands from the latest
ROBOT_STATE and sends them; at the end it compares the commanded targets with ground truth.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import (
    channels,
    chest_trajectory_t,
    footstep_list_t,
    footstep_t,
    neck_trajectory_t,
    pelvis_trajectory_t,
    se3_waypoint_t,
    so3_waypoint_t,
)
from robot.behavior.motion.trajectory_tracking import hand_pose_message, pose_waypoint
from robot.command_api.lcm_conversions import pose_message
from robot.model.robot_description import SIDES, load_robot_description
from robot.model.robot_frames import RobotFrames, from_state_message, mid_feet_z_up, yaw_of

FloatArray = npt.NDArray[np.float64]


@functools.cache
def _frames() -> RobotFrames:
    return RobotFrames(load_robot_description())


class ScenarioCommands(NamedTuple):
    """Messages to send and the targets ground truth is compared with.

    Attributes:
        messages: (channel, message) pairs, sent together.
        targets: name to pose (``pin.SE3``) or value the evaluation reads.
    """

    messages: list[tuple[str, Any]]
    targets: dict[str, Any]


def robot_poses(estimate: Any) -> dict[str, pin.SE3]:
    """The robot frames of a decoded ROBOT_STATE."""
    frames = _frames()
    pelvis, joints = from_state_message(estimate)
    return frames.poses_in_world(pelvis, frames.joint_array(joints))


# ------------------------------------------------------------------------------- footsteps


def plan_footsteps(
    estimate: Any,
    steps: int,
    step_length_m: float,
    step_width_m: float,
    turn_per_step_deg: float,
    first_side: str,
) -> list[tuple[str, pin.SE3]]:
    """Footsteps from the current stance: each moves the mid-feet frame by the step and turn.

    The last step brings the trailing foot beside the leading one, so the walk ends square.
    """
    poses = robot_poses(estimate)
    mid = mid_feet_z_up(poses["LeftSole"], poses["RightSole"])
    half_width_m = 0.5 * float(
        np.linalg.norm(poses["LeftSole"].translation[:2] - poses["RightSole"].translation[:2])
    )
    yaw = yaw_of(mid.rotation)
    position = mid.translation.copy()
    position[2] = 0.5 * (poses["LeftSole"].translation[2] + poses["RightSole"].translation[2])
    side = first_side
    planned = []
    for index in range(steps + 1):
        if index < steps:
            yaw += math.radians(turn_per_step_deg)
        rotation = pin.utils.rpyToMatrix(0.0, 0.0, yaw)
        if index < steps:
            position = position + rotation @ np.array([step_length_m, step_width_m, 0.0])
        sign = 1.0 if side == "LEFT" else -1.0
        sole = position + rotation @ np.array([0.0, sign * half_width_m, 0.0])
        planned.append((side, pin.SE3(rotation, sole)))
        side = SIDES[1 - SIDES.index(side)]
    return planned


def footstep_message(
    planned: list[tuple[str, pin.SE3]], swing_duration_s: float, transfer_duration_s: float
) -> footstep_list_t:
    """A footstep_list_t of planned footsteps."""
    message = footstep_list_t()
    message.command_id = 1
    message.execution_mode = footstep_list_t.OVERRIDE
    message.swing_duration_s = swing_duration_s
    message.swing_height_m = 0.08
    message.transfer_duration_s = transfer_duration_s
    message.final_transfer_duration_s = 0.3
    for index, (side, pose) in enumerate(planned):
        footstep = footstep_t()
        footstep.footstep_id = index + 1
        footstep.side = SIDES.index(side)
        footstep.sole_pose = pose_message(pose)
        message.footsteps.append(footstep)
    message.num_footsteps = len(message.footsteps)
    return message


def walk_commands(params: Mapping[str, float], estimate: Any) -> ScenarioCommands:
    """Walks ``steps`` steps of ``step_length_m``, ``step_width_m`` and ``turn_per_step_deg``."""
    width_m, turn_deg = params["step_width_m"], params["turn_per_step_deg"]
    first = "RIGHT" if (width_m < 0.0 or turn_deg < 0.0) else "LEFT"
    planned = plan_footsteps(
        estimate, int(params["steps"]), params["step_length_m"], width_m, turn_deg, first
    )
    finals = {side: pose for side, pose in planned}
    message = footstep_message(planned, params["swing_duration_s"], params["transfer_duration_s"])
    return ScenarioCommands(
        [(channels.CONTROLLER_FOOTSTEPS, message)],
        {f"{side.lower()}_sole": pose for side, pose in finals.items()},
    )


def stand_commands(params: Mapping[str, float], estimate: Any) -> ScenarioCommands:
    """Nothing to command: the final stance must stay where it started."""
    poses = robot_poses(estimate)
    return ScenarioCommands([], {"left_sole": poses["LeftSole"], "right_sole": poses["RightSole"]})


# ------------------------------------------------------------------------------ body parts


def hand_reach_commands(params: Mapping[str, float], estimate: Any) -> ScenarioCommands:
    """Moves the left palm by ``dx dy dz`` in the named frame, keeping its orientation."""
    poses = robot_poses(estimate)
    frame_name = "MidFeetZUp"
    frame = poses[frame_name]
    palm = poses["LeftPalm"]
    offset = np.array([params["target_dx_m"], params["target_dy_m"], params["target_dz_m"]])
    target = pin.SE3(palm.rotation, palm.translation + frame.rotation @ offset)
    message = hand_pose_message(
        "LEFT", [pose_waypoint(params["motion_duration_s"], frame.actInv(target))]
    )
    message.command_id = 2
    message.frame_name = frame_name
    return ScenarioCommands(
        [(channels.CONTROLLER_HAND_POSE_TRAJECTORY, message)],
        {
            "left_palm": target,
            "left_sole": poses["LeftSole"],
            "right_sole": poses["RightSole"],
        },
    )


def pose_body_commands(params: Mapping[str, float], estimate: Any) -> ScenarioCommands:
    """Chest yaw and pitch, pelvis height change and neck yaw and pitch, together."""
    poses = robot_poses(estimate)
    mid = mid_feet_z_up(poses["LeftSole"], poses["RightSole"])
    duration_s = params["motion_duration_s"]
    chest_rotation = mid.rotation @ pin.utils.rpyToMatrix(
        0.0, math.radians(params["chest_pitch_deg"]), math.radians(params["chest_yaw_deg"])
    )
    chest = chest_trajectory_t()
    chest.command_id = 3
    chest.execution_mode = 0
    chest.mode = chest_trajectory_t.MODE_ORIENTATION
    chest.frame_name = "world"
    waypoint = so3_waypoint_t()
    waypoint.time_s = duration_s
    waypoint.orientation = pose_message(pin.SE3(chest_rotation, np.zeros(3))).orientation
    chest.orientation_waypoints = [waypoint]
    chest.num_orientation_waypoints = 1
    pelvis_target = pin.SE3(poses["Pelvis"])
    pelvis_target.translation[2] += params["pelvis_height_change_m"]
    pelvis = pelvis_trajectory_t()
    pelvis.command_id = 4
    pelvis.execution_mode = 0
    pelvis.mode = pelvis_trajectory_t.MODE_HEIGHT
    pelvis.frame_name = "world"
    pelvis_waypoint = se3_waypoint_t()
    pelvis_waypoint.time_s = duration_s
    pelvis_waypoint.pose = pose_message(pelvis_target)
    pelvis.waypoints = [pelvis_waypoint]
    pelvis.num_waypoints = 1
    neck = neck_trajectory_t()
    neck.command_id = 5
    neck.execution_mode = 0
    neck.num_waypoints = 1
    neck.time_s = [duration_s]
    neck.yaw = [math.radians(params["neck_yaw_deg"])]
    neck.pitch = [math.radians(params["neck_pitch_deg"])]
    return ScenarioCommands(
        [
            (channels.CONTROLLER_CHEST_TRAJECTORY, chest),
            (channels.CONTROLLER_PELVIS_TRAJECTORY, pelvis),
            (channels.CONTROLLER_NECK_TRAJECTORY, neck),
        ],
        {
            "chest_rotation": chest_rotation,
            "pelvis_height_m": float(pelvis_target.translation[2]),
            "neck_yaw_rad": neck.yaw[0],
            "neck_pitch_rad": neck.pitch[0],
            "left_sole": poses["LeftSole"],
            "right_sole": poses["RightSole"],
        },
    )


# ------------------------------------------------------------------------------ evaluation


def _truth_poses(truth: Any) -> dict[str, pin.SE3]:
    poses = {}
    for name, pose in zip(truth.body_names, truth.body_poses):
        q = pose.orientation
        rotation = pin.Quaternion(q.w, q.x, q.y, q.z).normalized().matrix()
        poses[name] = pin.SE3(
            rotation, np.array([pose.position.x, pose.position.y, pose.position.z])
        )
    return poses


def _sole_offsets() -> dict[str, pin.SE3]:
    # the sole frames in their foot bodies, from the model at any configuration
    frames = _frames()
    upright = pin.SE3.Identity()
    joints = frames.joint_array({})
    world = frames.poses_in_world(upright, joints)
    frames.forward(upright, joints)
    return {
        side: frames.placement(f"{side.lower()}_foot").actInv(world[f"{side.title()}Sole"])
        for side in SIDES
    }


def evaluate(targets: Mapping[str, Any], truth: Any) -> dict[str, float]:
    """Errors of the final ground truth against the scenario's targets."""
    poses = _truth_poses(truth)
    metrics: dict[str, float] = {}
    offsets = _sole_offsets()
    stance_position, stance_yaw = [], []
    for side in SIDES:
        key = f"{side.lower()}_sole"
        if key not in targets:
            continue
        sole = poses[f"{side.lower()}_foot"] * offsets[side]
        target = targets[key]
        stance_position.append(float(np.linalg.norm(sole.translation[:2] - target.translation[:2])))
        stance_yaw.append(
            abs(
                math.degrees(
                    math.remainder(yaw_of(sole.rotation) - yaw_of(target.rotation), 2 * math.pi)
                )
            )
        )
    if stance_position:
        metrics["final_stance_position_error_m"] = max(stance_position)
        metrics["final_stance_yaw_error_deg"] = max(stance_yaw)
    if "left_palm" in targets:
        palm, target = poses["left_palm"], targets["left_palm"]
        metrics["hand_position_error_m"] = float(
            np.linalg.norm(palm.translation - target.translation)
        )
        metrics["hand_orientation_error_deg"] = math.degrees(
            float(np.linalg.norm(pin.log3(palm.rotation.T @ target.rotation)))
        )
    if "chest_rotation" in targets:
        chest = poses["chest"].rotation
        metrics["chest_orientation_error_deg"] = math.degrees(
            float(np.linalg.norm(pin.log3(chest.T @ targets["chest_rotation"])))
        )
    if "pelvis_height_m" in targets:
        metrics["pelvis_height_error_m"] = abs(
            float(poses["pelvis"].translation[2]) - targets["pelvis_height_m"]
        )
    if "neck_yaw_rad" in targets:
        joints = dict(zip(truth.joint_names, truth.position))
        metrics["neck_joint_error_deg"] = math.degrees(
            max(
                abs(joints["neck_yaw"] - targets["neck_yaw_rad"]),
                abs(joints["neck_pitch"] - targets["neck_pitch_rad"]),
            )
        )
    return metrics
