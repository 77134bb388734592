"""TASK_STATUS of the accepted commands against the robot now, the same for every robot."""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin

from lcmtypes import controller_mode_t, task_status_t, task_tracking_t
from robot.command_api.command_intake import CommandIntake, Refusal
from robot.command_api.lcm_conversions import orientation_vector, pose_vector
from robot.command_api.task_names import TASK_NAMES


def task_status(intake: CommandIntake, utime: int) -> task_status_t:
    """One task_tracking_t per body-part task, in ``TASK_NAMES`` order, at the observed time."""
    message = task_status_t()
    message.utime = utime
    message.tasks = [task_tracking(intake, name) for name in TASK_NAMES]
    message.num_tasks = len(message.tasks)
    return message


def task_tracking(intake: CommandIntake, name: str) -> task_tracking_t:
    """The tracking of one task (see ``TASK_NAMES``).

    ``desired`` is the active (or last) command's final target, ``actual`` the robot now;
    ``progress`` runs with the trajectory's time, and with the landed footsteps for walking.

    Raises:
        KeyError: not a task name.
    """
    if name not in TASK_NAMES:
        raise KeyError(f"unknown task {name!r}; known: {', '.join(TASK_NAMES)}")
    tracking = task_tracking_t()
    tracking.task_name = name
    commands = intake.body_parts
    poses = intake.poses
    refusal = intake.refusals.get(name)
    if refusal is not None:
        _refused_tracking(intake, tracking, name, refusal)
    elif name == "footsteps":
        _footstep_tracking(intake, tracking)
    elif name == "pelvis":
        queue = commands.pelvis_queue
        _segment_header(intake, tracking, queue)
        segment = queue.current()
        mid = commands.mid_feet()
        offset = commands.pelvis_offset if segment is None else segment.trajectory.final()
        standing = commands.standing_pelvis_in_mid_feet
        desired = mid * pin.SE3(offset.rotation, standing.translation + offset.translation)
        actual = poses["Pelvis"]
        if segment is not None and segment.kind == task_tracking_t.KIND_SCALAR:
            tracking.kind = task_tracking_t.KIND_SCALAR
            tracking.desired = [float(desired.translation[2])]
            tracking.actual = [float(actual.translation[2])]
            tracking.linear_error = abs(tracking.desired[0] - tracking.actual[0])
            tracking.angular_error = 0.0
        else:
            _fill_pose(tracking, desired, actual)
    elif name in ("left_foot", "right_foot"):
        side = name.split("_")[0].upper()
        actual = poses[f"{side.title()}Sole"]
        lifted = commands.lifted if commands.lifted and commands.lifted.side == side else None
        if lifted is None:
            tracking.active, tracking.progress, tracking.command_id = False, 1.0, 0
            _fill_pose(tracking, actual, actual)
        else:
            _segment_header(intake, tracking, lifted.queue)
            segment = lifted.queue.current()
            desired = actual if segment is None else segment.trajectory.final()
            _fill_pose(tracking, desired, actual)
    elif name in ("left_arm", "right_arm") and (
        commands.palm_queues[name.split("_")[0].upper()].current() is not None
    ):
        side = name.split("_")[0].upper()
        queue = commands.palm_queues[side]
        _segment_header(intake, tracking, queue)
        segment = queue.current()
        assert segment is not None
        control = commands.palm_control_frames.get(side, pin.SE3.Identity())
        actual = poses[f"{side.title()}Palm"] * control
        _fill_pose(tracking, segment.trajectory.final(), actual)
    elif name == "spine" and commands.chest_queue.current() is not None:
        queue = commands.chest_queue
        _segment_header(intake, tracking, queue)
        segment = queue.current()
        assert segment is not None
        desired_rotation = segment.trajectory.final().rotation
        actual_rotation = poses["Chest"].rotation
        tracking.kind = task_tracking_t.KIND_ORIENTATION
        tracking.desired = orientation_vector(desired_rotation)
        tracking.actual = orientation_vector(actual_rotation)
        tracking.linear_error = 0.0
        tracking.angular_error = float(
            np.linalg.norm(pin.log3(actual_rotation.T @ desired_rotation))
        )
    else:
        queue = commands.joint_queues[name]
        _segment_header(intake, tracking, queue)
        segment = queue.current()
        description = intake.description
        if segment is not None:
            indices = list(segment.joint_indices)
            desired_joints = segment.trajectory.final()
        else:
            group = name if name in description.joint_groups else None
            indices = list(description.joint_indices(group)) if group else []
            desired_joints = commands.hold[indices]
        actual_joints = intake.joints[indices]
        tracking.kind = task_tracking_t.KIND_JOINTS
        tracking.desired = [float(v) for v in desired_joints]
        tracking.actual = [float(v) for v in actual_joints]
        tracking.linear_error = 0.0
        tracking.angular_error = float(np.max(np.abs(desired_joints - actual_joints), initial=0.0))
    tracking.dimension = len(tracking.desired)
    return tracking


# the frame whose pose a refused task's target is compared with
_REFUSAL_FRAMES = {
    "left_arm": "LeftPalm",
    "right_arm": "RightPalm",
    "spine": "Chest",
    "pelvis": "Pelvis",
    "left_foot": "LeftSole",
    "right_foot": "RightSole",
}


def _refused_tracking(
    intake: CommandIntake, tracking: task_tracking_t, name: str, refusal: Refusal
) -> None:
    # inactive at progress 0 under the refused command's id: the sender sees it was not taken
    tracking.command_id = refusal.command_id
    tracking.active = False
    tracking.progress = 0.0
    target = refusal.target_in_world
    if name == "footsteps":
        left = intake.poses["LeftSole"].translation
        right = intake.poses["RightSole"].translation
        nearer = (
            "LeftSole"
            if ((target.translation - left) ** 2).sum() < ((target.translation - right) ** 2).sum()
            else "RightSole"
        )
        actual = intake.poses[nearer]
    else:
        actual = intake.poses[_REFUSAL_FRAMES[name]]
    _fill_pose(tracking, target, actual)
    if name == "spine":
        tracking.linear_error = 0.0


def _segment_header(intake: CommandIntake, tracking: task_tracking_t, queue: Any) -> None:
    segment = queue.current()
    playing = bool(queue.segments)
    tracking.command_id = 0 if segment is None else int(segment.command_id)
    tracking.active = playing and intake.mode == controller_mode_t.WALKING
    if segment is None or not playing:
        tracking.progress = 1.0
        return
    trajectory = segment.trajectory
    duration_s = trajectory.end_time_s - trajectory.start_time_s
    tracking.progress = (
        1.0
        if duration_s <= 0.0
        else float(np.clip((intake.now_s - trajectory.start_time_s) / duration_s, 0.0, 1.0))
    )


def _footstep_tracking(intake: CommandIntake, tracking: task_tracking_t) -> None:
    command_id, total, done = intake.footstep_progress
    walker = intake.walker()
    tracking.command_id = command_id
    tracking.active = walker.walking
    tracking.progress = 1.0 if not walker.walking else (done / total if total else 0.0)
    last = walker.queue[-1] if walker.queue else walker.swing_footstep
    if last is None:
        pose = intake.poses["MidFeetZUp"]
        _fill_pose(tracking, pose, pose)
        return
    _fill_pose(tracking, last.sole_pose, intake.poses[f"{last.side.title()}Sole"])


def _fill_pose(tracking: task_tracking_t, desired: pin.SE3, actual: pin.SE3) -> None:
    tracking.kind = task_tracking_t.KIND_POSE
    tracking.desired = pose_vector(desired)
    tracking.actual = pose_vector(actual)
    tracking.linear_error = float(np.linalg.norm(desired.translation - actual.translation))
    tracking.angular_error = float(np.linalg.norm(pin.log3(actual.rotation.T @ desired.rotation)))
