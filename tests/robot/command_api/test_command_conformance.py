"""The kinematic robot and the whole-body controller take every command alike.

The same command scripts run on both; the controller session is fed the kinematic robot's own
state, so both see the same robot and any difference in their answers, reasons, task status or
accepted footsteps comes from how they take commands, not from how they move.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import (
    arm_trajectory_t,
    channels,
    chest_trajectory_t,
    controller_mode_t,
    dexterous_hand_command_t,
    foot_trajectory_t,
    footstep_list_t,
    footstep_t,
    gripper_command_t,
    hand_pose_trajectory_t,
    neck_trajectory_t,
    pelvis_trajectory_t,
    so3_waypoint_t,
    whole_body_trajectory_t,
)
from robot.behavior.motion.trajectory_tracking import pose_waypoint
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.command_api.lcm_conversions import pose_message
from robot.control.wholebody.controller_session import ControllerSession
from robot.kinematic.kinematic_robot import KinematicRobot
from robot.model import load_robot_description
from robot.model.robot_description import RobotDescription

PERIOD_S = 0.01
"""The step of both robots: coarse, since only their command handling is compared [s]."""


class Step(NamedTuple):
    """One command of a script, sent at ``time_s`` after the start [s]."""

    time_s: float
    channel: str
    message: Any


Script = Callable[[KinematicRobot], list[Step]]
"""A script is built from the standing robot's frames (both robots stand the same)."""


class Run(NamedTuple):
    """What one robot said and did during a script.

    Attributes:
        outcomes: per step, accepted and reason.
        task_reports: per report, per task: id, active, progress, kind, desired, actual.
        footstep_plans: after each step, the walker's footsteps not started (fields of each).
        footstep_events: (footstep_id, status) in order.
        modes: per report, the mode and its reason.
    """

    outcomes: list[tuple[bool, str]]
    task_reports: list[list[tuple[Any, ...]]]
    footstep_plans: list[list[tuple[Any, ...]]]
    footstep_events: list[tuple[int, int]]
    modes: list[tuple[int, str]]


def _rounded(values: Sequence[float]) -> tuple[float, ...]:
    return tuple(round(float(v), 6) for v in values)


def _report(tasks: Sequence[Any]) -> list[tuple[Any, ...]]:
    rows = []
    for t in tasks:
        if t.task_name == "footsteps":
            # the two walk differently in time: compare whose footsteps, not how far along
            rows.append((t.task_name, t.command_id))
            continue
        rows.append(
            (
                t.task_name,
                t.command_id,
                t.active,
                round(t.progress, 6),
                t.kind,
                _rounded(t.desired),
                _rounded(t.actual),
            )
        )
    return rows


def _plan(walker: Any) -> list[tuple[Any, ...]]:
    return [
        (
            f.command_id,
            f.index,
            f.footstep_id,
            f.side,
            _rounded(f.sole_pose.translation),
            round(f.swing_duration_s, 6),
            round(f.swing_height_m, 6),
            round(f.transfer_duration_s, 6),
            round(f.final_transfer_duration_s, 6),
        )
        for f in walker.queue
    ]


def run_both(
    script: Script,
    duration_s: float,
    kinematic: KinematicRobot,
    dynamic: ControllerSession,
) -> tuple[Run, Run]:
    """Plays a script on both robots for ``duration_s``, the controller fed the kinematic state."""
    steps = sorted(script(kinematic), key=lambda step: step.time_s)
    runs = (Run([], [], [], [], []), Run([], [], [], [], []))
    first = dynamic.tick(kinematic.state_message())
    runs[1].footstep_events.extend((e.footstep_id, e.status) for e in first.footstep_events)
    ticks = int(round(duration_s / PERIOD_S))
    pending = list(steps)
    for tick in range(ticks + 1):
        now_s = kinematic.now_s
        while pending and pending[0].time_s <= now_s + 1e-9:
            step = pending.pop(0)
            for run, robot in zip(runs, (kinematic, dynamic)):
                outcome = robot.command(step.channel, step.message)
                run.outcomes.append((outcome.accepted, outcome.reason))
            runs[0].footstep_plans.append(_plan(kinematic.walking))
            runs[1].footstep_plans.append(_plan(dynamic.controller.walking))
        if tick == ticks:
            break
        kinematic.step(round(now_s + PERIOD_S, 9))
        output = dynamic.tick(kinematic.state_message())
        runs[0].footstep_events.extend(
            (e.footstep_id, e.status) for e in kinematic.take_footstep_events()
        )
        runs[1].footstep_events.extend((e.footstep_id, e.status) for e in output.footstep_events)
        if output.task_status is not None:
            runs[0].task_reports.append(_report(kinematic.task_status_message().tasks))
            runs[1].task_reports.append(_report(output.task_status.tasks))
            status = kinematic.controller_status_message()
            runs[0].modes.append((status.mode, status.mode_reason))
            runs[1].modes.append((output.status.mode, output.status.mode_reason))
    return runs


def differences(kinematic_run: Run, dynamic_run: Run) -> list[str]:
    """Where the two runs disagree, one line each (empty when they conform)."""
    found = []
    for index, (k, d) in enumerate(zip(kinematic_run.outcomes, dynamic_run.outcomes)):
        if k != d:
            found.append(f"step {index}: kinematic {k}, dynamic {d}")
    for index, (k, d) in enumerate(zip(kinematic_run.footstep_plans, dynamic_run.footstep_plans)):
        if k != d:
            found.append(f"footsteps after step {index}: kinematic {k}, dynamic {d}")
    for index, (k, d) in enumerate(zip(kinematic_run.task_reports, dynamic_run.task_reports)):
        for k_task, d_task in zip(k, d):
            if k_task != d_task:
                found.append(f"report {index}: kinematic {k_task}, dynamic {d_task}")
    # the mode reason differs by design at the start ("kinematic robot", "balancing")
    k_modes = [(mode, reason) for mode, reason in kinematic_run.modes if mode != 0]
    d_modes = [(mode, reason) for mode, reason in dynamic_run.modes if mode != 0]
    if k_modes != d_modes or len(kinematic_run.modes) != len(dynamic_run.modes):
        found.append(f"modes: kinematic {k_modes}, dynamic {d_modes}")
    k_events, d_events = kinematic_run.footstep_events, dynamic_run.footstep_events
    if k_events != d_events[: len(k_events)] and d_events != k_events[: len(d_events)]:
        found.append(f"footstep events: kinematic {k_events}, dynamic {d_events}")
    return found


# ------------------------------------------------------------------------------ message builders


def neck(command_id: int, yaw: float, pitch: float, *, mode: int = 0, time_s: float = 0.5) -> Any:
    message = neck_trajectory_t()
    message.command_id, message.execution_mode = command_id, mode
    message.num_waypoints = 1
    message.time_s, message.yaw, message.pitch = [time_s], [yaw], [pitch]
    return message


def arm(command_id: int, side: int, positions: Sequence[float], *, mode: int = 0) -> Any:
    message = arm_trajectory_t()
    message.command_id, message.side, message.execution_mode = command_id, side, mode
    message.num_waypoints = 1
    message.time_s = [0.5]
    message.positions = [list(positions)]
    message.velocities = [[0.0] * len(positions)]
    return message


def hand_pose(command_id: int, side: int, pose_in_world: pin.SE3, *, frame: str = "world") -> Any:
    message = hand_pose_trajectory_t()
    message.command_id, message.side, message.execution_mode = command_id, side, 0
    message.frame_name = frame
    message.control_frame = pose_message(pin.SE3.Identity())
    for weights in (message.position_weights, message.orientation_weights):
        weights.x = weights.y = weights.z = -1.0
    message.num_waypoints = 1
    message.waypoints = [pose_waypoint(0.5, pose_in_world)]
    return message


def chest_joints(command_id: int, positions: Sequence[float]) -> Any:
    message = chest_trajectory_t()
    message.command_id, message.execution_mode = command_id, 0
    message.mode = chest_trajectory_t.MODE_JOINTS
    message.num_joint_waypoints = 1
    message.joint_time_s, message.joint_positions = [0.5], [list(positions)]
    message.frame_name, message.num_orientation_waypoints = "", 0
    message.orientation_waypoints = []
    return message


def chest_orientation(command_id: int, rotation: np.ndarray, *, mode: int = -1) -> Any:
    message = chest_trajectory_t()
    message.command_id, message.execution_mode = command_id, 0
    message.mode = chest_trajectory_t.MODE_ORIENTATION if mode < 0 else mode
    message.num_joint_waypoints, message.joint_time_s, message.joint_positions = 0, [], []
    message.frame_name = "mid_feet"
    waypoint = so3_waypoint_t()
    waypoint.time_s = 0.5
    waypoint.orientation = pose_message(pin.SE3(rotation, np.zeros(3))).orientation
    message.num_orientation_waypoints, message.orientation_waypoints = 1, [waypoint]
    return message


def pelvis(command_id: int, pose_in_world: pin.SE3, *, mode: int = 0, time_s: float = 0.5) -> Any:
    message = pelvis_trajectory_t()
    message.command_id, message.execution_mode, message.mode = command_id, 0, mode
    message.frame_name = "world"
    message.num_waypoints, message.waypoints = 1, [pose_waypoint(time_s, pose_in_world)]
    return message


def foot(command_id: int, side: int, pose_in_world: pin.SE3, *, load_at_end: bool) -> Any:
    message = foot_trajectory_t()
    message.command_id, message.side, message.execution_mode = command_id, side, 0
    message.frame_name = "world"
    message.num_waypoints, message.waypoints = 1, [pose_waypoint(0.5, pose_in_world)]
    message.load_at_end = load_at_end
    return message


def hand(command_id: int, side: int, mode: int, values: Sequence[float]) -> Any:
    message = dexterous_hand_command_t()
    message.command_id, message.side, message.mode = command_id, side, mode
    if mode == dexterous_hand_command_t.MODE_VELOCITY:
        message.positions, message.velocities = [0.0] * 6, list(values)
    else:
        message.positions, message.velocities = list(values), [0.0] * 6
    return message


def gripper(command_id: int, side: int, aperture_m: float, force_n: float = 20.0) -> Any:
    message = gripper_command_t()
    message.command_id, message.side = command_id, side
    message.aperture, message.force_limit = aperture_m, force_n
    return message


def whole_body(
    command_id: int,
    names: Sequence[str],
    rows: Sequence[Sequence[float]],
    *,
    times_s: Sequence[float] | None = None,
    mode: int = 0,
    pelvis_poses: Sequence[pin.SE3] = (),
) -> Any:
    message = whole_body_trajectory_t()
    message.command_id, message.execution_mode = command_id, mode
    message.joint_names, message.num_joints = list(names), len(names)
    message.positions = [list(row) for row in rows]
    message.num_waypoints = len(rows)
    message.time_s = (
        list(times_s) if times_s is not None else [0.5 * (i + 1) for i in range(len(rows))]
    )
    message.frame_name = "world"
    message.pelvis_poses = [pose_message(p) for p in pelvis_poses]
    message.num_pelvis_poses = len(pelvis_poses)
    return message


def footsteps(
    command_id: int,
    steps: Sequence[tuple[int, pin.SE3]],
    *,
    mode: int = 0,
    swing_s: float = 0.0,
    height_m: float = 0.0,
    transfer_s: float = 0.0,
    final_transfer_s: float = 0.0,
) -> Any:
    message = footstep_list_t()
    message.command_id, message.execution_mode = command_id, mode
    message.swing_duration_s, message.swing_height_m = swing_s, height_m
    message.transfer_duration_s, message.final_transfer_duration_s = transfer_s, final_transfer_s
    message.footsteps = []
    for index, (side, pose) in enumerate(steps):
        footstep = footstep_t()
        footstep.footstep_id = command_id * 100 + index
        footstep.side = side
        footstep.sole_pose = pose_message(pose)
        message.footsteps.append(footstep)
    message.num_footsteps = len(message.footsteps)
    return message


def mode(requested: int, reason: str = "") -> Any:
    message = controller_mode_t()
    message.mode, message.reason = requested, reason
    return message


def shifted(pose: pin.SE3, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> pin.SE3:
    return pin.SE3(pose.rotation, pose.translation + np.array([dx, dy, dz]))


def turned(pose: pin.SE3, roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0) -> pin.SE3:
    return pin.SE3(pose.rotation @ pin.utils.rpyToMatrix(roll, pitch, yaw), pose.translation)


# ------------------------------------------------------------------------------------- scripts

EDGE_M = 0.005
"""How far inside or outside a limit the edge cases go [m, rad]."""


def neck_and_arms(robot: KinematicRobot) -> list[Step]:
    description = robot.description
    ready = list(description.arm_preset("READY", "RIGHT"))
    neck_channel, arm_channel = (
        channels.CONTROLLER_NECK_TRAJECTORY,
        channels.CONTROLLER_ARM_TRAJECTORY,
    )
    short = neck(3, 0.3, 0.0)
    short.pitch = []
    backwards = neck(4, 0.3, 0.0)
    backwards.num_waypoints, backwards.time_s = 2, [0.5, 0.2]
    backwards.yaw, backwards.pitch = [0.1, 0.2], [0.0, 0.0]
    empty = neck(5, 0.0, 0.0)
    empty.num_waypoints, empty.time_s, empty.yaw, empty.pitch = 0, [], [], []
    return [
        Step(0.0, neck_channel, neck(1, 0.4, 0.2)),
        Step(0.0, neck_channel, neck(2, -0.3, 0.0, mode=1)),
        Step(0.05, neck_channel, short),
        Step(0.05, neck_channel, backwards),
        Step(0.05, neck_channel, empty),
        Step(0.05, neck_channel, neck(6, math.nan, 0.0)),
        Step(0.05, neck_channel, neck(7, 0.1, 0.0, mode=7)),
        Step(0.1, arm_channel, arm(11, 1, ready)),
        Step(0.1, arm_channel, arm(12, 0, [9.0] * 7)),
        Step(0.1, arm_channel, arm(13, 5, [0.0] * 7)),
        Step(0.1, arm_channel, arm(14, 0, [0.0] * 6)),
        Step(0.2, neck_channel, arm(15, 0, ready)),
        Step(0.2, "NOT_A_CHANNEL", neck(16, 0.0, 0.0)),
    ]


def palms_and_chest(robot: KinematicRobot) -> list[Step]:
    chest = robot.frame_pose_in_world("Chest")
    palm = robot.frame_pose_in_world("LeftPalm")
    reach = COMMAND_LIMITS.palm_reach_m
    direction = (palm.translation - chest.translation) / np.linalg.norm(
        palm.translation - chest.translation
    )
    inside = pin.SE3(palm.rotation, chest.translation + (reach - EDGE_M) * direction)
    outside = pin.SE3(palm.rotation, chest.translation + (reach + EDGE_M) * direction)
    near = shifted(robot.frame_pose_in_world("RightPalm"), dx=0.1, dz=0.1)
    channel = channels.CONTROLLER_HAND_POSE_TRAJECTORY
    tilt = COMMAND_LIMITS.chest_max_tilt_rad
    bad_quaternion = hand_pose(25, 0, near)
    bad_quaternion.waypoints[0].pose.orientation.w = 0.0
    return [
        Step(0.0, channel, hand_pose(21, 1, near)),
        Step(0.0, channel, hand_pose(22, 0, inside)),
        Step(0.1, channel, hand_pose(23, 0, outside)),
        Step(0.1, channel, hand_pose(24, 0, near, frame="door_pnael")),
        Step(0.1, channel, bad_quaternion),
        Step(0.2, channels.CONTROLLER_CHEST_TRAJECTORY, chest_joints(31, [0.2, 0.1, 0.0])),
        Step(
            0.8,
            channels.CONTROLLER_CHEST_TRAJECTORY,
            chest_orientation(32, pin.utils.rpyToMatrix(0.0, tilt - EDGE_M, 0.3)),
        ),
        Step(
            0.9,
            channels.CONTROLLER_CHEST_TRAJECTORY,
            chest_orientation(33, pin.utils.rpyToMatrix(0.0, tilt + EDGE_M, 0.0)),
        ),
        Step(0.9, channels.CONTROLLER_CHEST_TRAJECTORY, chest_orientation(34, np.eye(3), mode=9)),
    ]


def pelvis_box(robot: KinematicRobot) -> list[Step]:
    start = robot.pelvis_pose_in_world
    lower = COMMAND_LIMITS.pelvis_reach_lower_m
    upper = COMMAND_LIMITS.pelvis_reach_upper_m
    turn = COMMAND_LIMITS.pelvis_max_turn_rad
    channel = channels.CONTROLLER_PELVIS_TRAJECTORY
    steps = [Step(0.0, channel, pelvis(40, shifted(start, dz=-0.1), mode=1))]
    command_id = 41
    for axis in range(3):
        for bound in (lower[axis], upper[axis]):
            for margin in (-EDGE_M, EDGE_M):
                offset = np.zeros(3)
                offset[axis] = bound + (margin if bound > 0 else -margin)
                steps.append(
                    Step(0.6, channel, pelvis(command_id, shifted(start, *offset), time_s=0.3))
                )
                command_id += 1
    steps.append(Step(0.6, channel, pelvis(command_id, turned(start, yaw=turn + EDGE_M))))
    steps.append(Step(0.6, channel, pelvis(command_id + 1, turned(start, pitch=turn - EDGE_M))))
    steps.append(Step(0.6, channel, pelvis(command_id + 2, start, mode=5)))
    return steps


def one_foot(robot: KinematicRobot) -> list[Step]:
    left = robot.frame_pose_in_world("LeftSole")
    right = robot.frame_pose_in_world("RightSole")
    reach = COMMAND_LIMITS.foot_max_distance_m
    below = COMMAND_LIMITS.foot_below_tolerance_m
    channel = channels.CONTROLLER_FOOT_TRAJECTORY
    return [
        Step(0.0, channel, foot(51, 0, shifted(right, dy=reach + EDGE_M), load_at_end=False)),
        Step(0.0, channel, foot(52, 0, shifted(left, dz=-below - EDGE_M), load_at_end=False)),
        Step(0.0, channel, foot(53, 0, shifted(left, dx=0.05, dz=0.1), load_at_end=False)),
        Step(0.1, channel, foot(54, 1, shifted(right, dz=0.1), load_at_end=False)),
        Step(0.1, channels.CONTROLLER_FOOTSTEPS, footsteps(55, [(0, shifted(left, dx=0.1))])),
        Step(0.2, channels.CONTROLLER_WHOLE_BODY_TRAJECTORY, whole_body(56, ["neck_yaw"], [[0.1]])),
        Step(
            1.0,
            channel,
            foot(57, 0, shifted(right, dy=reach - EDGE_M), load_at_end=False),
        ),
        Step(2.0, channel, foot(58, 0, shifted(left, dx=0.05), load_at_end=True)),
    ]


def hands_and_gripper(robot: KinematicRobot) -> list[Step]:
    position = dexterous_hand_command_t.MODE_POSITION
    velocity = dexterous_hand_command_t.MODE_VELOCITY
    hand_channel = channels.CONTROLLER_HAND_COMMAND
    gripper_channel = channels.CONTROLLER_GRIPPER_COMMAND
    return [
        Step(0.0, hand_channel, hand(61, 0, position, [1.0, 1.0, 1.0, 1.0, 0.8, -0.5])),
        Step(0.3, hand_channel, hand(62, 0, velocity, [-1.0, 0.5, 0.0, 0.0, 0.0, 0.0])),
        Step(0.3, hand_channel, hand(63, 1, position, [0.0] * 6)),
        Step(0.3, hand_channel, hand(64, 0, 5, [0.0] * 6)),
        Step(0.3, hand_channel, hand(65, 0, position, [math.inf] + [0.0] * 5)),
        Step(0.0, gripper_channel, gripper(71, 1, 0.06)),
        Step(0.2, gripper_channel, gripper(72, 1, 0.5)),
        Step(0.2, gripper_channel, gripper(73, 1, -0.01)),
        Step(0.2, gripper_channel, gripper(74, 0, 0.03)),
    ]


def whole_body_replay(robot: KinematicRobot) -> list[Step]:
    pelvis_pose = robot.pelvis_pose_in_world
    channel = channels.CONTROLLER_WHOLE_BODY_TRAJECTORY
    names = ["neck_yaw", "spine_pitch", "left_elbow", "left_knee"]
    rows = [[0.2, 0.1, 1.0, 0.3], [0.3, 0.15, 1.2, 0.4]]
    queued_empty = whole_body(84, names, [], mode=1)
    mismatched = whole_body(85, names, rows, pelvis_poses=[pelvis_pose])
    return [
        Step(
            0.0,
            channel,
            whole_body(81, names, rows, pelvis_poses=[pelvis_pose, shifted(pelvis_pose, dz=-0.05)]),
        ),
        Step(0.3, channel, whole_body(82, ["not_a_joint"], [[0.0]])),
        Step(0.3, channel, whole_body(83, names, rows, mode=1)),
        Step(0.3, channel, queued_empty),
        Step(0.3, channel, mismatched),
        Step(0.8, channel, whole_body(86, names, [])),
    ]


def walking(robot: KinematicRobot) -> list[Step]:
    left = robot.frame_pose_in_world("LeftSole")
    right = robot.frame_pose_in_world("RightSole")
    reach = COMMAND_LIMITS.step_max_distance_m
    rise = COMMAND_LIMITS.step_max_rise_m
    channel = channels.CONTROLLER_FOOTSTEPS
    zero_quaternion = footsteps(94, [(0, shifted(left, dx=0.1))])
    zero_quaternion.footsteps[0].sole_pose.orientation.w = 0.0
    negative_transfer = footsteps(95, [(0, shifted(left, dx=0.1))], transfer_s=-0.1)
    too_far = footsteps(92, [(0, shifted(right, dy=reach + EDGE_M))])
    too_high = footsteps(93, [(0, shifted(left, dz=rise + EDGE_M))])
    # zero durations and heights take the defaults, on both robots alike
    plan = [
        (0, shifted(left, dx=0.15)),
        (1, shifted(right, dx=0.3)),
        (0, shifted(left, dx=0.3)),
    ]
    return [
        Step(0.0, channel, too_far),
        Step(0.0, channel, too_high),
        Step(0.0, channel, zero_quaternion),
        Step(0.0, channel, negative_transfer),
        Step(0.0, channel, footsteps(96, [(0, shifted(right, dy=reach - EDGE_M))], mode=0)),
        Step(0.0, channel, footsteps(91, plan)),
        Step(0.05, channel, footsteps(97, [(1, shifted(right, dx=0.3, dy=0.0))], mode=1)),
        Step(
            0.05,
            channel,
            footsteps(
                98,
                [(1, shifted(right, dx=0.45))],
                mode=1,
                swing_s=0.5,
                height_m=0.05,
                transfer_s=0.3,
                final_transfer_s=0.4,
            ),
        ),
        Step(0.1, channels.CONTROLLER_WHOLE_BODY_TRAJECTORY, whole_body(99, ["neck_yaw"], [[0.1]])),
        Step(
            0.1,
            channels.CONTROLLER_FOOT_TRAJECTORY,
            foot(100, 0, shifted(left, dz=0.1), load_at_end=False),
        ),
    ]


def modes(robot: KinematicRobot) -> list[Step]:
    return [
        Step(0.0, channels.CONTROLLER_NECK_TRAJECTORY, neck(101, 0.4, 0.0, time_s=1.0)),
        Step(0.2, channels.CONTROLLER_MODE, mode(controller_mode_t.DAMPING, "test")),
        Step(0.3, channels.CONTROLLER_NECK_TRAJECTORY, neck(102, 0.1, 0.0)),
        Step(0.3, channels.CONTROLLER_MODE, mode(9)),
        Step(0.4, channels.CONTROLLER_MODE, mode(controller_mode_t.WALKING)),
        Step(0.5, channels.CONTROLLER_NECK_TRAJECTORY, neck(103, -0.2, 0.0)),
        Step(0.5, channels.CONTROLLER_NECK_TRAJECTORY, footsteps(104, [])),
        Step(0.6, channels.CONTROLLER_MODE, mode(controller_mode_t.STOP)),
        Step(0.7, channels.CONTROLLER_MODE, mode(controller_mode_t.WALKING, "again")),
    ]


SCRIPTS: dict[str, tuple[Script, float]] = {
    "neck_and_arms": (neck_and_arms, 0.8),
    "palms_and_chest": (palms_and_chest, 1.6),
    "pelvis_box": (pelvis_box, 1.2),
    "one_foot": (one_foot, 2.8),
    "hands_and_gripper": (hands_and_gripper, 1.2),
    "whole_body_replay": (whole_body_replay, 1.5),
    "walking": (walking, 4.0),
    "modes": (modes, 1.0),
}
"""Every script with how long it runs [s]: every message type, good, bad and at the limits."""


def robots(
    description: RobotDescription,
    kinematic_limits: Any = COMMAND_LIMITS,
    dynamic_limits: Any = COMMAND_LIMITS,
) -> tuple[KinematicRobot, ControllerSession]:
    """A fresh pair, standing alike."""
    dynamic = ControllerSession(description, limits=dynamic_limits)
    # its fall check judges dynamics the kinematic state it is fed does not have (a lifted foot
    # with the weight never shifted); the commands, not the balance, are compared here
    dynamic.safety.fall = lambda *_: ""  # type: ignore[method-assign]
    return KinematicRobot(description, limits=kinematic_limits), dynamic


@pytest.fixture(scope="module")
def description() -> RobotDescription:
    return load_robot_description()


@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_both_robots_answer_every_command_alike(description: RobotDescription, name: str) -> None:
    script, duration_s = SCRIPTS[name]
    kinematic_run, dynamic_run = run_both(script, duration_s, *robots(description))
    assert len(kinematic_run.outcomes) == len(dynamic_run.outcomes) > 0
    # each script has good and bad commands, so both answers occur
    assert {accepted for accepted, _ in kinematic_run.outcomes} == {True, False}
    assert kinematic_run.task_reports
    assert differences(kinematic_run, dynamic_run) == []


# a limit moved past the edge cases of its script, on one robot only
CHANGED_LIMITS = [
    ("palms_and_chest", "palm_reach_m", COMMAND_LIMITS.palm_reach_m + 0.02),
    ("palms_and_chest", "chest_max_tilt_rad", COMMAND_LIMITS.chest_max_tilt_rad - 0.02),
    ("pelvis_box", "pelvis_reach_upper_m", (0.1, 0.06, 0.02)),
    ("pelvis_box", "pelvis_max_turn_rad", COMMAND_LIMITS.pelvis_max_turn_rad + 0.02),
    ("one_foot", "foot_max_distance_m", COMMAND_LIMITS.foot_max_distance_m - 0.02),
    ("one_foot", "weight_shift_s", COMMAND_LIMITS.weight_shift_s / 2.0),
    ("walking", "step_max_distance_m", COMMAND_LIMITS.step_max_distance_m - 0.02),
    ("walking", "swing_height_m", COMMAND_LIMITS.swing_height_m + 0.02),
    ("walking", "swing_duration_s", COMMAND_LIMITS.swing_duration_s + 0.1),
    ("walking", "transfer_duration_s", COMMAND_LIMITS.transfer_duration_s + 0.1),
    ("hands_and_gripper", "hand_speed_rad_per_s", 2.0 * COMMAND_LIMITS.hand_speed_rad_per_s),
    ("hands_and_gripper", "gripper_speed_m_per_s", 2.0 * COMMAND_LIMITS.gripper_speed_m_per_s),
]


@pytest.mark.parametrize(
    ("side", "name", "field", "value"),
    # every limit, each changed on one robot, both robots taking turns
    [(("kinematic", "dynamic")[i % 2], *change) for i, change in enumerate(CHANGED_LIMITS)],
)
def test_a_limit_changed_on_one_robot_alone_is_detected(
    description: RobotDescription, side: str, name: str, field: str, value: object
) -> None:
    changed = dataclasses.replace(COMMAND_LIMITS, **{field: value})
    pair = robots(
        description,
        kinematic_limits=changed if side == "kinematic" else COMMAND_LIMITS,
        dynamic_limits=changed if side == "dynamic" else COMMAND_LIMITS,
    )
    script, duration_s = SCRIPTS[name]
    assert differences(*run_both(script, duration_s, *pair)) != []
