"""Rules shared by the motion executors: targets, limits, poses on the wire, and task tracking."""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from behaviors.errors import StackError
from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.pose_tracking_status import PoseTrackingStatus
from lcmtypes import hand_pose_trajectory_t, pose3d_t, se3_waypoint_t
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.model.robot_description import RobotDescription, load_robot_description

FloatArray = npt.NDArray[np.float64]

DEFAULT_JOINT_TOLERANCE_RAD = math.radians(5.0)
"""Largest joint error accepted at the end by nodes whose definition has no tolerance."""
DEFAULT_POSITION_TOLERANCE_M = 0.03
"""Position error accepted at the end by pose nodes whose definition has no tolerance."""
DEFAULT_ORIENTATION_TOLERANCE_RAD = math.radians(10.0)
"""Orientation error accepted at the end by pose nodes whose definition has no tolerance."""
LIMIT_SLACK = 1e-9
"""Round-off allowed past a joint limit (presets and degree conversions land on the limit)."""


class MotionCommandError(StackError, ValueError):
    """A motion node cannot be commanded: a target is out of range, not finite, or malformed."""


@functools.cache
def robot_description() -> RobotDescription:
    """The humanoid's description, loaded once per process."""
    return load_robot_description()


def require_finite(values: Iterable[float], what: str) -> FloatArray:
    """The values as an array; raises MotionCommandError naming ``what`` if any is NaN or inf."""
    array = np.asarray(list(values), dtype=float)
    if not np.isfinite(array).all():
        raise MotionCommandError(f"{what} must be finite, got {array.tolist()}")
    return array


def joint_targets_rad(group: str, angles_deg: Iterable[float], what: str) -> FloatArray:
    """Checked joint targets of a group, converted from degrees.

    Out-of-range targets are refused rather than clamped: a clamped pose is a different pose
    from the one the operator authored, so the node fails and names the joint to fix.

    Args:
        group: the robot description's joint group (``neck``, ``left_arm``, ...).
        angles_deg: one angle per joint of the group, in group order [deg].
        what: the field the angles come from, for messages.

    Returns:
        The targets [rad].

    Raises:
        MotionCommandError: wrong count, non-finite, or outside a joint's limits.
    """
    return check_joint_targets(group, np.radians(require_finite(angles_deg, what)), what)


def check_joint_targets(group: str, targets_rad: FloatArray, what: str) -> FloatArray:
    """Raise MotionCommandError unless ``targets_rad`` fits the group's joint count and limits."""
    description = robot_description()
    names = description.joint_group(group)
    targets = require_finite(targets_rad, what)
    if targets.shape != (len(names),):
        raise MotionCommandError(
            f"{what}: {group} has {len(names)} joints ({', '.join(names)}), got {targets.size}"
        )
    indices = list(description.joint_indices(group))
    lower = description.position_lower[indices]
    upper = description.position_upper[indices]
    for name, value, low, high in zip(names, targets, lower, upper, strict=True):
        if value < low - LIMIT_SLACK or value > high + LIMIT_SLACK:
            raise MotionCommandError(
                f"{what}: {name} target {math.degrees(value):.1f} deg is outside its limits "
                f"[{math.degrees(low):.1f}, {math.degrees(high):.1f}] deg; refused, not clamped"
            )
    return targets


def resolve_in_world(
    context: ExecutionContext, record: Mapping[str, Any], parent_frame_name: str
) -> pin.SE3:
    """The world pose of an authored pose, resolved against the live frame tree now.

    Raises:
        UnknownFrameError: ``parent_frame_name`` is not in the tree (the message names it).
    """
    return context.frames.resolve(Pose3D.from_record(record), str(parent_frame_name))


def pose_message(pose: pin.SE3) -> Any:
    """A ``pose3d_t`` of a rigid transform; raises MotionCommandError if it is not finite."""
    position = require_finite(pose.translation, "pose position")
    quaternion = pin.Quaternion(pose.rotation)
    quaternion.normalize()
    message = pose3d_t()
    message.position.x, message.position.y, message.position.z = (float(v) for v in position)
    message.orientation.w = float(quaternion.w)
    message.orientation.x = float(quaternion.x)
    message.orientation.y = float(quaternion.y)
    message.orientation.z = float(quaternion.z)
    return message


def pose_waypoint(time_s: float, pose: pin.SE3) -> Any:
    """An ``se3_waypoint_t`` at rest at ``pose``, ``time_s`` after the trajectory starts."""
    waypoint = se3_waypoint_t()
    waypoint.time_s = float(time_s)
    waypoint.pose = pose_message(pose)
    return waypoint


CONTROLLER_DEFAULT_WEIGHT = -1.0
"""A negative task weight asks the controller for its default."""


def hand_pose_message(side: str, waypoints: list[Any]) -> Any:
    """A ``hand_pose_trajectory_t`` moving one palm through world waypoints (OVERRIDE)."""
    message = hand_pose_trajectory_t()
    message.side = hand_pose_trajectory_t.LEFT if side == "LEFT" else hand_pose_trajectory_t.RIGHT
    message.execution_mode = hand_pose_trajectory_t.OVERRIDE
    message.frame_name = WORLD_FRAME_NAME
    message.control_frame = pose3d_t()
    message.control_frame.orientation.w = 1.0  # the palm itself
    for weights in (message.position_weights, message.orientation_weights):
        weights.x = weights.y = weights.z = CONTROLLER_DEFAULT_WEIGHT
    message.num_waypoints = len(waypoints)
    message.waypoints = waypoints
    return message


class TaskTracker:
    """Follows one command through the controller's status of one task.

    Each tick, given ``context.task_status[task_name]``:

    - the task reports our command id: its errors are copied into the state; progress >= 1 with
      both errors within tolerance is SUCCEEDED; inactive before progress 1 means the
      controller refused or dropped it (an unreachable pose): FAILED with a log line saying how
      far the robot is from the target; anything else RUNNING;
    - it reports another, non-zero id (not one of ours) that is newer than ours, or any other id
      after it had reported ours: our command was superseded, FAILED with a log line;
    - no status yet, an older id (the controller has not taken ours yet) or 0 (holding): RUNNING.

    Args:
        task_name: the controller task, e.g. ``neck`` or ``left_arm``.
        command_id: the id ``context.command`` returned for our command.
        joint_space: the task reports a largest joint error (copied to ``jointError``) rather
            than a pose error (``positionError``, ``orientationError``).
        position_tolerance_m: position error accepted at the end [m].
        angular_tolerance_rad: orientation or largest joint error accepted at the end [rad].
    """

    def __init__(
        self,
        task_name: str,
        command_id: int,
        *,
        joint_space: bool,
        position_tolerance_m: float = DEFAULT_POSITION_TOLERANCE_M,
        angular_tolerance_rad: float | None = None,
    ) -> None:
        self.task_name = task_name
        self.command_id = command_id
        self.joint_space = joint_space
        self.position_tolerance_m = position_tolerance_m
        if angular_tolerance_rad is None:
            angular_tolerance_rad = (
                DEFAULT_JOINT_TOLERANCE_RAD if joint_space else DEFAULT_ORIENTATION_TOLERANCE_RAD
            )
        self.angular_tolerance_rad = angular_tolerance_rad
        self.own_command_ids = {command_id}
        self.acknowledged = False

    def follow(self, command_id: int) -> None:
        """Track a newer command of our own (e.g. a resend) instead; it supersedes nothing."""
        self.own_command_ids.add(command_id)
        self.command_id = command_id

    def superseded_by(self, context: ExecutionContext) -> int | None:
        """The id of the command that replaced ours on the task, or None."""
        task = context.task_status.get(self.task_name)
        if task is None:
            return None
        task_id = int(task.command_id)
        if task_id in self.own_command_ids:
            self.acknowledged = self.acknowledged or task_id == self.command_id
            return None
        if task_id != 0 and (task_id > self.command_id or self.acknowledged):
            return task_id
        return None

    def _dropped_message(self, linear_error_m: float, angular_error_rad: float) -> str:
        if self.joint_space:
            left = f"{math.degrees(angular_error_rad):.1f} deg from the target joint angles"
        else:
            left = (
                f"{linear_error_m * 100.0:.1f} cm and {math.degrees(angular_error_rad):.1f} deg "
                "from the target"
            )
        return (
            f"the controller refused or dropped command {self.command_id} on task "
            f"'{self.task_name}' before finishing (out of reach?); the robot is {left}"
        )

    def update(self, state: ActionNodeState, context: ExecutionContext) -> ActionOutcome:
        """The outcome so far; copies the tracking errors into ``state``."""
        other_id = self.superseded_by(context)
        if other_id is not None:
            state.log(
                "ERROR",
                f"command {self.command_id} on task '{self.task_name}' was superseded by "
                f"command {other_id}",
                context.now_s,
            )
            return ActionOutcome.FAILED
        task = context.task_status.get(self.task_name)
        if task is None or int(task.command_id) != self.command_id:
            return ActionOutcome.RUNNING
        linear_error_m, angular_error_rad = require_finite(
            (task.linear_error, task.angular_error), f"tracking errors of task '{self.task_name}'"
        )
        copy_errors(state, float(linear_error_m), float(angular_error_rad), self.joint_space)
        if not task.active and task.progress < 1.0:
            message = self._dropped_message(float(linear_error_m), float(angular_error_rad))
            state.log("ERROR", message, context.now_s)
            return ActionOutcome.FAILED
        within = (
            linear_error_m <= self.position_tolerance_m
            and angular_error_rad <= self.angular_tolerance_rad
        )
        if task.progress >= 1.0 and within:
            return ActionOutcome.SUCCEEDED
        return ActionOutcome.RUNNING


def copy_errors(
    state: ActionNodeState, linear_error_m: float, angular_error_rad: float, joint_space: bool
) -> None:
    """Write tracking errors into the state's status fields that it has.

    Joint tasks go to ``jointError`` [deg] where the state has it, pose tasks to
    ``positionError`` [m] and ``orientationError`` [deg]. A pose-only state (spine) tracking
    joints gets its largest joint error in ``orientationError``.
    """
    angular_error_deg = math.degrees(angular_error_rad)
    if joint_space and "jointError" in state.fields:
        state.joint_error = angular_error_deg  # type: ignore[attr-defined]
        return
    if isinstance(state, PoseTrackingStatus):
        state.position_error = linear_error_m
        state.orientation_error = angular_error_deg
