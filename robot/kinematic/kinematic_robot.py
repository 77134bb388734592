"""A robot that takes the controller's commands and moves kinematically: no dynamics, no LCM."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import (
    arm_trajectory_t,
    channels,
    chest_trajectory_t,
    controller_mode_t,
    controller_status_t,
    dexterous_hand_command_t,
    foot_trajectory_t,
    footstep_list_t,
    footstep_status_t,
    gripper_command_t,
    hand_pose_trajectory_t,
    neck_trajectory_t,
    pelvis_trajectory_t,
    robot_state_estimate_t,
    task_status_t,
    task_tracking_t,
    twist3d_t,
    whole_body_trajectory_t,
)
from robot.command_api.command_checks import (
    is_override,
    matrix,
    side_name,
    sized,
    waypoint_times,
)
from robot.command_api.command_errors import CommandRejectedError
from robot.command_api.command_parsing import (
    check_footstep_list,
    check_step_reach,
    footstep_request,
    gripper_slides,
    hand_command,
    trajectory_frame,
    whole_body_command,
)
from robot.command_api.lcm_conversions import (
    check_finite,
    orientation_vector,
    pose_message,
    pose_vector,
    rotation_from_quaternion,
    se3_from_pose,
    vector_message,
)
from robot.command_api.task_names import TASK_NAMES
from robot.command_api.trajectories import (
    MINIMUM_JERK_PEAK_SPEED_RATIO,
    JointTrajectory,
    JointVelocityRun,
    PoseTrajectory,
    Segment,
    TrajectoryQueue,
)
from robot.kinematic.frame_ik import ORIENTATION, POSE, POSITION, solve_frame_ik
from robot.model.robot_description import SIDES, RobotDescription
from robot.state.robot_frames import RobotFrames, mid_feet_z_up

FloatArray = npt.NDArray[np.float64]

QP_SOLVER_NAME = "kinematic"
JOINT_TASKS = ("neck", "left_arm", "right_arm", "spine", "left_hand", "right_gripper")
SOLE_FRAMES = {"LEFT": "left_sole", "RIGHT": "right_sole"}
PALM_FRAMES = {"LEFT": "left_palm", "RIGHT": "right_palm"}

# what counts as reached, the same tolerances the behaviors' palm-pose checks use
IK_POSITION_TOLERANCE_M = 0.01
IK_ANGLE_TOLERANCE_RAD = math.radians(3.0)
GRIPPER_APERTURE_SPEED_M_PER_S = 0.1
HAND_DEFAULT_SPEED_RAD_PER_S = 2.0
DEFAULT_SWING_HEIGHT_M = 0.1
# the pelvis box, relative to the standing pelvis in the mid-feet frame, the legs can follow
PELVIS_REACH_LOWER_M = np.array([-0.15, -0.12, -0.30])
PELVIS_REACH_UPPER_M = np.array([0.15, 0.12, 0.02])
PELVIS_MAX_TILT_RAD = 0.4


class CommandOutcome(NamedTuple):
    """Whether a command was taken, and why not.

    Attributes:
        accepted: it changes what the robot does.
        reason: empty when accepted; otherwise what was wrong.
    """

    accepted: bool
    reason: str = ""


class CommandRejection(NamedTuple):
    """A refused command, for logs and tests.

    Attributes:
        time_s: robot time at which it was refused [s].
        channel: the channel it came on.
        command_id: its command_id, or 0 when it has none.
        reason: what was wrong.
    """

    time_s: float
    channel: str
    command_id: int
    reason: str


@dataclass
class _Failure:
    # a well-formed command the robot cannot do (unreachable IK): shown on its task
    command_id: int
    kind: int
    desired: list[float]
    actual: list[float]
    linear_error: float
    angular_error: float


class _Refused(Exception):
    def __init__(self, reason: str, task: str = "", failure: _Failure | None = None) -> None:
        super().__init__(reason)
        self.task = task
        self.failure = failure


@dataclass(frozen=True)
class _PlannedFootstep:
    command_id: int
    index: int
    footstep_id: int
    side: int
    sole_pose: pin.SE3
    swing_duration_s: float
    swing_height_m: float
    transfer_duration_s: float
    final_transfer_duration_s: float


class KinematicRobot:
    """The controller's command API on a robot that moves exactly as commanded.

    It starts standing at the standing posture with the mid-feet frame at the world origin,
    facing +x. Commands start at the robot time of the last ``step``; trajectory frames
    (``frame_name``) are resolved when the command arrives. The pelvis keeps its commanded
    offset from the mid-feet frame (``MidFeetZUp`` of the current soles), so it follows the feet
    while walking; the legs are solved by inverse kinematics every step to keep the soles where
    the footsteps and foot trajectories put them.

    Task status: ``desired`` is the active command's final target, ``actual`` the robot now, so
    errors shrink to zero as ``progress`` reaches 1. A well-formed command the robot cannot do
    (an unreachable palm pose or chest orientation) is refused and shown on its task with its
    command_id, ``active`` false, progress 0 and the error left by the best solution.

    Args:
        description: the robot description.
        now_s: robot time at the start [s].
    """

    def __init__(self, description: RobotDescription, now_s: float = 0.0) -> None:
        self.description = description
        self.frames = RobotFrames(description)
        self.rejections: list[CommandRejection] = []
        self.mode = controller_mode_t.WALKING
        self._now_s = now_s
        self._period_s = 0.0
        self._lower = np.asarray(description.position_lower, dtype=float)
        self._upper = np.asarray(description.position_upper, dtype=float)
        self._joints = np.array(description.standing_posture, dtype=float)
        self._velocities = np.zeros_like(self._joints)
        upright = pin.SE3(np.eye(3), np.array([0.0, 0.0, description.standing_pelvis_height_m]))
        standing = self.frames.poses_in_world(upright, self._joints)
        # the pelvis in the mid-feet frame at the standing posture, which walking keeps
        self._standing_pelvis_offset = standing["MidFeetZUp"].actInv(upright)
        self._pelvis_offset = pin.SE3(self._standing_pelvis_offset)
        self._pelvis = pin.SE3(self._standing_pelvis_offset)
        self._pelvis_twist = np.zeros(6)
        self._soles = {
            side: self._pelvis * upright.actInv(standing[f"{side.title()}Sole"]) for side in SIDES
        }
        self._loaded = {side: True for side in SIDES}
        self._joint_queues: dict[str, TrajectoryQueue[FloatArray]] = {
            name: TrajectoryQueue() for name in (*JOINT_TASKS, "whole_body")
        }
        self._pelvis_queue: TrajectoryQueue[pin.SE3] = TrajectoryQueue()
        self._foot_queues: dict[str, TrajectoryQueue[pin.SE3]] = {
            side: TrajectoryQueue() for side in SIDES
        }
        self._failures: dict[str, _Failure] = {}
        self._footsteps: list[_PlannedFootstep] = []
        self._phase = controller_status_t.STANDING
        self._phase_end_s = now_s
        self._final_transfer = False
        self._swing: tuple[_PlannedFootstep, PoseTrajectory] | None = None
        self._footstep_command = (0, 0, 0)  # command_id, its footsteps, those completed
        self._events: list[footstep_status_t] = []
        self._poses: dict[str, pin.SE3] = {}
        self._solve_legs()
        self._poses = self.frames.poses_in_world(self._pelvis, self._joints)

    # ----------------------------------------------------------------------------- commands

    @property
    def now_s(self) -> float:
        """Robot time of the last step [s]."""
        return self._now_s

    @property
    def rejected_count(self) -> int:
        """Commands refused since the start."""
        return len(self.rejections)

    @property
    def joint_positions(self) -> FloatArray:
        """A copy of the joint positions, in description order [rad, m]."""
        return self._joints.copy()

    @property
    def pelvis_pose_in_world(self) -> pin.SE3:
        """A copy of the pelvis pose in world."""
        return pin.SE3(self._pelvis)

    def frame_pose_in_world(self, name: str) -> pin.SE3:
        """The world pose of a robot frame (``ROBOT_FRAME_NAMES``) after the last step."""
        return pin.SE3(self._poses[name])

    def command(self, channel: str, message: Any) -> CommandOutcome:
        """Takes a decoded command from its channel.

        Args:
            channel: one of the CONTROLLER_* command channel constants.
            message: the decoded message of that channel's type.

        Returns:
            Whether it was accepted; a refused command changes nothing but its task's failure
            report (unreachable targets) and is appended to ``rejections``.
        """
        command_id = int(getattr(message, "command_id", 0))
        handler = self._handlers().get(channel)
        try:
            if handler is None:
                raise _Refused(
                    f"unknown command channel {channel!r}; known: {', '.join(self._handlers())}"
                )
            expected = channels.CHANNEL_TYPES[channel]
            if type(message).__name__ != expected:
                raise _Refused(f"{channel} carries {expected}, got {type(message).__name__}")
            if self.mode != controller_mode_t.WALKING and channel != channels.CONTROLLER_MODE:
                raise _Refused(f"the robot is in controller mode {self.mode}, not WALKING")
            handler(message)
        except (_Refused, CommandRejectedError) as error:
            self.rejections.append(CommandRejection(self._now_s, channel, command_id, str(error)))
            if isinstance(error, _Refused) and error.failure is not None:
                self._failures[error.task] = error.failure
            return CommandOutcome(False, str(error))
        return CommandOutcome(True)

    def _handlers(self) -> dict[str, Any]:
        return {
            channels.CONTROLLER_NECK_TRAJECTORY: self._neck,
            channels.CONTROLLER_ARM_TRAJECTORY: self._arm,
            channels.CONTROLLER_HAND_POSE_TRAJECTORY: self._hand_pose,
            channels.CONTROLLER_CHEST_TRAJECTORY: self._chest,
            channels.CONTROLLER_PELVIS_TRAJECTORY: self._pelvis_command,
            channels.CONTROLLER_FOOT_TRAJECTORY: self._foot,
            channels.CONTROLLER_HAND_COMMAND: self._hand,
            channels.CONTROLLER_GRIPPER_COMMAND: self._gripper,
            channels.CONTROLLER_WHOLE_BODY_TRAJECTORY: self._whole_body,
            channels.CONTROLLER_FOOTSTEPS: self._footstep_list,
            channels.CONTROLLER_MODE: self._mode,
        }

    def _neck(self, message: neck_trajectory_t) -> None:
        times_s = waypoint_times(message.num_waypoints, message.time_s, "neck")
        yaw = sized(message.yaw, message.num_waypoints, "neck yaw")
        pitch = sized(message.pitch, message.num_waypoints, "neck pitch")
        positions = np.column_stack([yaw, pitch])
        self._play_joints("neck", message, times_s, positions)

    def _arm(self, message: arm_trajectory_t) -> None:
        side = side_name(message.side, "arm")
        times_s = waypoint_times(message.num_waypoints, message.time_s, "arm")
        positions = matrix(message.positions, message.num_waypoints, 7, "arm positions")
        self._play_joints(f"{side.lower()}_arm", message, times_s, positions)

    def _chest(self, message: chest_trajectory_t) -> None:
        if message.mode == chest_trajectory_t.MODE_JOINTS:
            times_s = waypoint_times(message.num_joint_waypoints, message.joint_time_s, "chest")
            positions = matrix(message.joint_positions, message.num_joint_waypoints, 3, "spine")
            self._play_joints("spine", message, times_s, positions)
            return
        if message.mode != chest_trajectory_t.MODE_ORIENTATION:
            raise _Refused(
                f"unknown chest mode {message.mode}; known: MODE_JOINTS, MODE_ORIENTATION"
            )
        waypoints = sized(message.orientation_waypoints, message.num_orientation_waypoints, "chest")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "chest")
        frame = self._trajectory_frame(message.frame_name)
        targets = [
            frame.rotation @ rotation_from_quaternion(w.orientation, "chest orientation")
            for w in waypoints
        ]
        queue = self._joint_queues["spine"]
        seed = self._seed(queue, message.execution_mode, self.description.joint_indices("spine"))
        indices = self.description.joint_indices("spine")
        solutions = []
        for rotation in targets:
            target = pin.SE3(rotation, np.zeros(3))
            result = solve_frame_ik(
                self.frames, self._pelvis, seed, "chest", indices, target, task=ORIENTATION
            )
            if result.angular_error_rad > IK_ANGLE_TOLERANCE_RAD:
                actual = self.frames.placement("chest").rotation
                raise _Refused(
                    f"chest orientation out of the spine's reach "
                    f"({math.degrees(result.angular_error_rad):.1f} deg left)",
                    task="spine",
                    failure=_Failure(
                        message.command_id,
                        task_tracking_t.KIND_ORIENTATION,
                        orientation_vector(rotation),
                        orientation_vector(actual),
                        0.0,
                        result.angular_error_rad,
                    ),
                )
            seed = result.joint_positions
            solutions.append(seed[list(indices)])
        self._play_joints(
            "spine",
            message,
            times_s,
            np.array(solutions),
            kind=task_tracking_t.KIND_ORIENTATION,
            target=pin.SE3(targets[-1], np.zeros(3)),
        )

    def _hand_pose(self, message: hand_pose_trajectory_t) -> None:
        side = side_name(message.side, "hand pose")
        waypoints = sized(message.waypoints, message.num_waypoints, "hand pose")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "hand pose")
        frame = self._trajectory_frame(message.frame_name)
        control_frame = se3_from_pose(message.control_frame, "control frame")
        weights = message.orientation_weights
        check_finite("orientation weights", weights.x, weights.y, weights.z)
        # all-zero orientation weights leave the orientation free; per-axis weights are not modelled
        task = POSITION if (weights.x, weights.y, weights.z) == (0.0, 0.0, 0.0) else POSE
        targets = [frame * se3_from_pose(w.pose, "hand pose waypoint") for w in waypoints]
        task_name = f"{side.lower()}_arm"
        indices = self.description.joint_indices(task_name)
        seed = self._seed(self._joint_queues[task_name], message.execution_mode, indices)
        solutions = []
        for target in targets:
            result = solve_frame_ik(
                self.frames,
                self._pelvis,
                seed,
                PALM_FRAMES[side],
                indices,
                target,
                control_frame=control_frame,
                task=task,
            )
            angle_ok = task == POSITION or result.angular_error_rad <= IK_ANGLE_TOLERANCE_RAD
            if result.position_error_m > IK_POSITION_TOLERANCE_M or not angle_ok:
                reached = self.frames.placement(PALM_FRAMES[side]) * control_frame
                raise _Refused(
                    f"{side} palm pose out of reach ({result.position_error_m * 100:.1f} cm, "
                    f"{math.degrees(result.angular_error_rad):.1f} deg left)",
                    task=task_name,
                    failure=_Failure(
                        message.command_id,
                        task_tracking_t.KIND_POSE,
                        pose_vector(target),
                        pose_vector(reached),
                        result.position_error_m,
                        result.angular_error_rad,
                    ),
                )
            seed = result.joint_positions
            solutions.append(seed[list(indices)])
        self._play_joints(
            task_name,
            message,
            times_s,
            np.array(solutions),
            kind=task_tracking_t.KIND_POSE,
            target=targets[-1],
            control_frame=control_frame,
        )

    def _hand(self, message: dexterous_hand_command_t) -> None:
        command = hand_command(message, self.description)
        velocities = command.velocities
        indices = self.description.joint_indices("left_hand")
        queue = self._joint_queues["left_hand"]
        start = self._joints[list(indices)]
        if command.mode == dexterous_hand_command_t.MODE_VELOCITY:
            run = JointVelocityRun(
                self._now_s,
                start,
                velocities,
                self._lower[list(indices)],
                self._upper[list(indices)],
            )
            queue.override(
                Segment(message.command_id, run, task_tracking_t.KIND_JOINTS, joint_indices=indices)
            )
            self._failures.pop("left_hand", None)
            return
        target = np.clip(command.positions, self._lower[list(indices)], self._upper[list(indices)])
        speeds = np.where(
            np.abs(velocities) > 0.0, np.abs(velocities), HAND_DEFAULT_SPEED_RAD_PER_S
        )
        duration_s = MINIMUM_JERK_PEAK_SPEED_RATIO * float(np.max(np.abs(target - start) / speeds))
        trajectory = JointTrajectory(self._now_s, start, (duration_s,), target[np.newaxis, :])
        queue.override(
            Segment(
                message.command_id, trajectory, task_tracking_t.KIND_JOINTS, joint_indices=indices
            )
        )
        self._failures.pop("left_hand", None)

    def _gripper(self, message: gripper_command_t) -> None:
        target = gripper_slides(message, self.description)
        indices = self.description.joint_indices("right_gripper")
        start = self._joints[list(indices)]
        duration_s = MINIMUM_JERK_PEAK_SPEED_RATIO * float(
            2.0 * np.max(np.abs(target - start)) / GRIPPER_APERTURE_SPEED_M_PER_S
        )
        trajectory = JointTrajectory(self._now_s, start, (duration_s,), target[np.newaxis, :])
        self._joint_queues["right_gripper"].override(
            Segment(
                message.command_id, trajectory, task_tracking_t.KIND_JOINTS, joint_indices=indices
            )
        )
        self._failures.pop("right_gripper", None)

    def _pelvis_command(self, message: pelvis_trajectory_t) -> None:
        if message.mode not in (pelvis_trajectory_t.MODE_POSE, pelvis_trajectory_t.MODE_HEIGHT):
            raise _Refused(f"unknown pelvis mode {message.mode}; known: MODE_POSE, MODE_HEIGHT")
        waypoints = sized(message.waypoints, message.num_waypoints, "pelvis")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "pelvis")
        frame = self._trajectory_frame(message.frame_name)
        reference = self._reference()
        queue = self._pelvis_queue
        override = is_override(message.execution_mode)
        tail = queue.tail()
        previous = (
            pin.SE3(self._pelvis_offset) if override or tail is None else tail.trajectory.final()
        )
        offsets = []
        for waypoint in waypoints:
            pose_in_world = frame * se3_from_pose(waypoint.pose, "pelvis waypoint")
            offset = reference.actInv(pose_in_world)
            if message.mode == pelvis_trajectory_t.MODE_HEIGHT:
                offset = pin.SE3(previous.rotation, previous.translation.copy())
                offset.translation[2] = pose_in_world.translation[2] - reference.translation[2]
            _check_pelvis_reach(offset, self._standing_pelvis_offset)
            offsets.append(offset)
            previous = offset
        kind = (
            task_tracking_t.KIND_SCALAR
            if message.mode == pelvis_trajectory_t.MODE_HEIGHT
            else task_tracking_t.KIND_POSE
        )
        self._play_pose(queue, message.command_id, override, times_s, offsets, kind, "pelvis")

    def _foot(self, message: foot_trajectory_t) -> None:
        side = side_name(message.side, "foot")
        if self._walking():
            raise _Refused("foot trajectories are refused while walking")
        other = SIDES[1 - SIDES.index(side)]
        if not self._loaded[other] or self._foot_queues[other].segments:
            raise _Refused(f"cannot lift the {side} foot: the {other} foot is not supporting")
        waypoints = sized(message.waypoints, message.num_waypoints, "foot")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "foot")
        frame = self._trajectory_frame(message.frame_name)
        poses = [frame * se3_from_pose(w.pose, "foot waypoint") for w in waypoints]
        for pose in poses:
            check_step_reach(pose, self._soles[other], f"{side} foot waypoint")
        queue = self._foot_queues[side]
        override = is_override(message.execution_mode)
        self._play_pose(
            queue,
            message.command_id,
            override,
            times_s,
            poses,
            task_tracking_t.KIND_POSE,
            f"{side.lower()}_foot",
            target=bool(message.load_at_end),
        )
        self._loaded[side] = False

    def _whole_body(self, message: whole_body_trajectory_t) -> None:
        if self._walking():
            raise _Refused("whole-body trajectories are refused while walking")
        command = whole_body_command(message, self.description)
        if command.stop:
            self._joint_queues["whole_body"].clear()
            self._pelvis_queue.clear()
            return
        offsets = []
        if command.pelvis_poses:
            frame = self._trajectory_frame(message.frame_name)
            reference = self._reference()
            for pose in command.pelvis_poses:
                offset = reference.actInv(frame * pose)
                _check_pelvis_reach(offset, self._standing_pelvis_offset)
                offsets.append(offset)
        # the legs keep the feet where they are, so the recording's leg joints are not replayed
        self._play_joints(
            "whole_body",
            message,
            command.times_s,
            command.positions,
            joint_indices=command.joint_indices,
        )
        if offsets:
            self._play_pose(
                self._pelvis_queue,
                message.command_id,
                command.override,
                command.times_s,
                offsets,
                task_tracking_t.KIND_POSE,
                "pelvis",
            )

    def _footstep_list(self, message: footstep_list_t) -> None:
        override = check_footstep_list(message)
        if not all(self._loaded.values()) or any(q.segments for q in self._foot_queues.values()):
            raise _Refused("footsteps are refused while a foot is lifted by a foot trajectory")
        queued = [] if override else list(self._footsteps)
        stance = {side: pin.SE3(pose) for side, pose in self._soles.items()}
        if self._swing is not None:
            stance[SIDES[self._swing[0].side]] = self._swing[0].sole_pose
        for step in queued:
            stance[SIDES[step.side]] = step.sole_pose
        planned = []
        for index, footstep in enumerate(message.footsteps):
            side, pose, swing_duration_s, swing_height_m = footstep_request(footstep, index)
            swing_s = swing_duration_s if swing_duration_s > 0 else message.swing_duration_s
            if swing_s <= 0.0:
                raise _Refused(f"footstep {index} has no positive swing duration")
            height_m = next(
                (h for h in (swing_height_m, message.swing_height_m) if h > 0.0),
                DEFAULT_SWING_HEIGHT_M,
            )
            check_step_reach(pose, stance[SIDES[1 - SIDES.index(side)]], f"footstep {index}")
            stance[side] = pose
            planned.append(
                _PlannedFootstep(
                    message.command_id,
                    index,
                    int(footstep.footstep_id),
                    SIDES.index(side),
                    pose,
                    swing_s,
                    height_m,
                    message.transfer_duration_s,
                    message.final_transfer_duration_s,
                )
            )
        self._footsteps = queued + planned
        if planned:
            done = (
                0
                if override or self._footstep_command[0] != message.command_id
                else self._footstep_command[2]
            )
            total = len(planned) + (
                0
                if override or self._footstep_command[0] != message.command_id
                else self._footstep_command[1]
            )
            self._footstep_command = (message.command_id, total, done)
            if self._phase == controller_status_t.STANDING or self._final_transfer:
                self._phase = controller_status_t.TRANSFER
                self._final_transfer = False
                self._phase_end_s = self._now_s + planned[0].transfer_duration_s
        self._failures.pop("footsteps", None)

    def _mode(self, message: controller_mode_t) -> None:
        known = (controller_mode_t.WALKING, controller_mode_t.DAMPING, controller_mode_t.STOP)
        if message.mode not in known:
            raise _Refused(f"unknown controller mode {message.mode}; known: WALKING, DAMPING, STOP")
        if message.mode != controller_mode_t.WALKING:
            # a kinematic robot cannot fall: leaving WALKING just stops every motion where it is
            for queue in self._joint_queues.values():
                queue.clear()
            self._pelvis_queue.clear()
            for foot_queue in self._foot_queues.values():
                foot_queue.clear()
            self._footsteps = []
        self.mode = message.mode

    # ------------------------------------------------------------------------- command parts

    def _play_joints(
        self,
        task_name: str,
        message: Any,
        times_s: tuple[float, ...],
        positions: FloatArray,
        *,
        kind: int = task_tracking_t.KIND_JOINTS,
        target: object = None,
        control_frame: pin.SE3 | None = None,
        joint_indices: tuple[int, ...] | None = None,
    ) -> None:
        indices = (
            self.description.joint_indices(task_name) if joint_indices is None else joint_indices
        )
        check_finite(f"{task_name} positions", *positions.ravel())
        lower, upper = self._lower[list(indices)], self._upper[list(indices)]
        clamped = np.clip(positions, lower, upper)
        queue = self._joint_queues[task_name]
        override = is_override(message.execution_mode)
        tail = queue.tail()
        if override or tail is None or tail.joint_indices != indices:
            start_s, start = self._now_s, self._joints[list(indices)]
        else:
            start_s, start = queue.queue_start_s(self._now_s), tail.trajectory.final()
        trajectory = JointTrajectory(start_s, start, times_s, clamped)
        segment = Segment(message.command_id, trajectory, kind, target, control_frame, indices)
        self._enqueue(queue, segment, override, task_name)

    def _play_pose(
        self,
        queue: TrajectoryQueue[pin.SE3],
        command_id: int,
        override: bool,
        times_s: tuple[float, ...],
        poses: Sequence[pin.SE3],
        kind: int,
        task_name: str,
        target: object = None,
    ) -> None:
        tail = queue.tail()
        current = (
            self._pelvis_offset
            if queue is self._pelvis_queue
            else self._soles[task_name.split("_")[0].upper()]
        )
        if override or tail is None:
            start_s, start = self._now_s, pin.SE3(current)
        else:
            start_s, start = queue.queue_start_s(self._now_s), tail.trajectory.final()
        trajectory = PoseTrajectory(start_s, start, times_s, tuple(poses))
        segment: Segment[pin.SE3] = Segment(command_id, trajectory, kind, target)
        self._enqueue(queue, segment, override, task_name)

    def _enqueue(
        self, queue: TrajectoryQueue[Any], segment: Segment[Any], override: bool, task_name: str
    ) -> None:
        """Replace or extend a task's queue; a new command clears the task's last refusal."""
        if override:
            queue.override(segment)
        else:
            queue.queue(segment)
        self._failures.pop(task_name, None)

    def _seed(
        self, queue: TrajectoryQueue[FloatArray], execution_mode: int, indices: tuple[int, ...]
    ) -> FloatArray:
        # IK of queued waypoints starts where the queue ends, so the solution joins it smoothly
        seed = self._joints.copy()
        tail = queue.tail()
        if not is_override(execution_mode) and tail is not None and tail.joint_indices == indices:
            seed[list(indices)] = tail.trajectory.final()
        return seed

    def _trajectory_frame(self, frame_name: str) -> pin.SE3:
        return trajectory_frame(frame_name, self._poses)

    def _reference(self) -> pin.SE3:
        return mid_feet_z_up(self._soles["LEFT"], self._soles["RIGHT"])

    def _walking(self) -> bool:
        return self._phase != controller_status_t.STANDING or bool(self._footsteps)

    # --------------------------------------------------------------------------------- stepping

    def step(self, now_s: float) -> None:
        """Advances every trajectory, the walking and the legs to a robot time.

        Args:
            now_s: robot time [s]; a time before the last step holds the state.
        """
        period_s = max(now_s - self._now_s, 0.0)
        now_s = max(now_s, self._now_s)
        previous_joints, previous_pelvis = self._joints.copy(), pin.SE3(self._pelvis)
        self._now_s, self._period_s = now_s, period_s
        self._advance_walking(now_s)
        for side, queue in self._foot_queues.items():
            was_playing = bool(queue.segments)
            sole = queue.advance(now_s)
            if sole is not None:
                self._soles[side] = sole
            if was_playing and not queue.segments and queue.last is not None:
                self._loaded[side] = bool(queue.last.target)
        offset = self._pelvis_queue.advance(now_s)
        if offset is not None:
            self._pelvis_offset = offset
        self._pelvis = self._reference() * self._pelvis_offset
        # whole-body last, so that a replay wins over body-part commands on the joints it drives
        for name, joint_queue in self._joint_queues.items():
            positions = joint_queue.advance(now_s)
            segment = joint_queue.current()
            if positions is not None and segment is not None:
                indices = list(segment.joint_indices)
                self._joints[indices] = np.clip(
                    positions, self._lower[indices], self._upper[indices]
                )
        self._solve_legs()
        self._poses = self.frames.poses_in_world(self._pelvis, self._joints)
        if period_s > 0.0:
            self._velocities = (self._joints - previous_joints) / period_s
            self._pelvis_twist = pin.log6(previous_pelvis.actInv(self._pelvis)).vector / period_s

    def _solve_legs(self) -> None:
        for side in SIDES:
            indices = self.description.joint_indices(f"{side.lower()}_leg")
            result = solve_frame_ik(
                self.frames,
                self._pelvis,
                self._joints,
                SOLE_FRAMES[side],
                indices,
                self._soles[side],
                max_iterations=30,
            )
            self._joints = result.joint_positions

    def _advance_walking(self, now_s: float) -> None:
        while True:
            if self._phase == controller_status_t.STANDING:
                return
            if self._phase == controller_status_t.TRANSFER:
                if now_s < self._phase_end_s:
                    return
                if self._final_transfer or not self._footsteps:
                    self._phase, self._final_transfer = controller_status_t.STANDING, False
                    return
                step = self._footsteps.pop(0)
                side = SIDES[step.side]
                swing = PoseTrajectory(
                    self._phase_end_s,
                    pin.SE3(self._soles[side]),
                    (step.swing_duration_s,),
                    (step.sole_pose,),
                    (step.swing_height_m,),
                )
                self._swing = (step, swing)
                self._phase = controller_status_t.SWING
                self._emit(footstep_status_t.STARTED, step, self._phase_end_s, self._soles[side])
                self._phase_end_s = swing.end_time_s
                continue
            assert self._swing is not None
            step, swing = self._swing
            side = SIDES[step.side]
            if now_s < self._phase_end_s:
                self._soles[side] = swing.sample(now_s)
                return
            self._soles[side] = pin.SE3(step.sole_pose)
            self._swing = None
            self._emit(footstep_status_t.COMPLETED, step, self._phase_end_s, step.sole_pose)
            command_id, total, done = self._footstep_command
            if command_id == step.command_id:
                self._footstep_command = (command_id, total, done + 1)
            self._phase = controller_status_t.TRANSFER
            if self._footsteps:
                self._phase_end_s += self._footsteps[0].transfer_duration_s
            else:
                self._final_transfer = True
                self._phase_end_s += step.final_transfer_duration_s

    def _emit(self, status: int, step: _PlannedFootstep, time_s: float, actual: pin.SE3) -> None:
        event = footstep_status_t()
        event.utime = _utime(time_s)
        event.status = status
        event.command_id = step.command_id
        event.footstep_index = step.index
        event.footstep_id = step.footstep_id
        event.side = step.side
        event.desired_sole_pose = pose_message(step.sole_pose)
        event.actual_sole_pose = pose_message(actual)
        self._events.append(event)

    # ---------------------------------------------------------------------------------- outputs

    def take_footstep_events(self) -> list[footstep_status_t]:
        """The footstep STARTED / COMPLETED events since the last call, in order."""
        events, self._events = self._events, []
        return events

    def state_message(self) -> robot_state_estimate_t:
        """The robot state, as the estimator would publish it."""
        message = robot_state_estimate_t()
        message.utime = _utime(self._now_s)
        message.pelvis_pose = pose_message(self._pelvis)
        twist = twist3d_t()
        twist.linear = vector_message(self._pelvis_twist[:3])
        twist.angular = vector_message(self._pelvis_twist[3:])
        message.pelvis_twist = twist
        message.num_joints = len(self.description.joint_names)
        message.joint_names = list(self.description.joint_names)
        message.position = [float(v) for v in self._joints]
        message.velocity = [float(v) for v in self._velocities]
        swing_side = None if self._swing is None else SIDES[self._swing[0].side]
        message.left_foot_in_contact = self._loaded["LEFT"] and swing_side != "LEFT"
        message.right_foot_in_contact = self._loaded["RIGHT"] and swing_side != "RIGHT"
        return message

    def controller_status_message(self) -> controller_status_t:
        """The controller status, labelled ``qp_solver="kinematic"``."""
        message = controller_status_t()
        message.utime = _utime(self._now_s)
        message.mode = self.mode
        message.walking_state = self._phase
        swing_side = None if self._swing is None else self._swing[0].side
        message.support_side = {
            None: controller_status_t.SUPPORT_BOTH,
            footstep_status_t.LEFT: controller_status_t.SUPPORT_RIGHT,
            footstep_status_t.RIGHT: controller_status_t.SUPPORT_LEFT,
        }[swing_side]
        message.footsteps_remaining = len(self._footsteps) + (self._swing is not None)
        message.current_footstep_id = 0 if self._swing is None else self._swing[0].footstep_id
        ground = self._reference().translation.copy()
        ground[:2] = self._pelvis.translation[:2]
        message.capture_point_desired = vector_message(ground)
        message.capture_point_actual = vector_message(ground)
        message.cmp_desired = vector_message(ground)
        message.qp_ok = True
        message.qp_solver = QP_SOLVER_NAME
        message.qp_setup_time_s = 0.0
        message.qp_solve_time_s = 0.0
        message.tick_compute_time_s = 0.0
        message.tick_period_s = self._period_s
        message.ticks_overrun = 0
        message.mode_reason = "kinematic robot"
        message.commands_rejected = len(self.rejections)
        last = self.rejections[-1] if self.rejections else None
        message.last_rejection = "" if last is None else f"{last.channel}: {last.reason}"
        return message

    def task_status_message(self) -> task_status_t:
        """One task_tracking_t per body-part task, in ``TASK_NAMES`` order."""
        message = task_status_t()
        message.utime = _utime(self._now_s)
        message.tasks = [self._task_tracking(name) for name in TASK_NAMES]
        message.num_tasks = len(message.tasks)
        return message

    def task_tracking(self, task_name: str) -> task_tracking_t:
        """The tracking of one task (see ``TASK_NAMES``)."""
        if task_name not in TASK_NAMES:
            raise KeyError(f"unknown task {task_name!r}; known: {', '.join(TASK_NAMES)}")
        return self._task_tracking(task_name)

    def _task_tracking(self, name: str) -> task_tracking_t:
        tracking = task_tracking_t()
        tracking.task_name = name
        failure = self._failures.get(name)
        if failure is not None:
            tracking.command_id = failure.command_id
            tracking.active = False
            tracking.progress = 0.0
            tracking.kind = failure.kind
            tracking.desired, tracking.actual = failure.desired, failure.actual
            tracking.linear_error, tracking.angular_error = (
                failure.linear_error,
                failure.angular_error,
            )
        elif name == "footsteps":
            self._footstep_tracking(tracking)
        elif name == "pelvis":
            self._pose_tracking(tracking, self._pelvis_queue, None)
        elif name in ("left_foot", "right_foot"):
            side = name.split("_")[0].upper()
            self._pose_tracking(tracking, self._foot_queues[side], side)
        else:
            self._joint_tracking(tracking, self._joint_queues[name], name)
        tracking.dimension = len(tracking.desired)
        return tracking

    def _progress(self, segment: Segment[Any] | None, playing: bool) -> float:
        if segment is None:
            return 1.0
        trajectory = segment.trajectory
        duration_s = trajectory.end_time_s - trajectory.start_time_s
        if not playing or duration_s <= 0.0:
            return 1.0 if not playing or self._now_s >= trajectory.end_time_s else 0.0
        return float(np.clip((self._now_s - trajectory.start_time_s) / duration_s, 0.0, 1.0))

    def _joint_tracking(
        self, tracking: task_tracking_t, queue: TrajectoryQueue[FloatArray], name: str
    ) -> None:
        segment = queue.current()
        playing = bool(queue.segments)
        tracking.command_id = 0 if segment is None else segment.command_id
        tracking.active = playing
        tracking.progress = self._progress(segment, playing)
        if segment is not None and segment.kind == task_tracking_t.KIND_POSE:
            assert isinstance(segment.target, pin.SE3) and segment.control_frame is not None
            side = "LEFT" if name == "left_arm" else "RIGHT"
            actual = self.frames_pose(PALM_FRAMES[side]) * segment.control_frame
            self._fill_pose(tracking, segment.target, actual)
            return
        if segment is not None and segment.kind == task_tracking_t.KIND_ORIENTATION:
            assert isinstance(segment.target, pin.SE3)
            tracking.kind = task_tracking_t.KIND_ORIENTATION
            actual_rotation = self._poses["Chest"].rotation
            tracking.desired = orientation_vector(segment.target.rotation)
            tracking.actual = orientation_vector(actual_rotation)
            tracking.linear_error = 0.0
            tracking.angular_error = float(
                np.linalg.norm(pin.log3(actual_rotation.T @ segment.target.rotation))
            )
            return
        if segment is not None:
            indices = list(segment.joint_indices)
        elif name in self.description.joint_groups:
            indices = list(self.description.joint_indices(name))
        else:
            indices = []
        actual_joints = self._joints[indices]
        desired = actual_joints if segment is None else segment.trajectory.final()
        tracking.kind = task_tracking_t.KIND_JOINTS
        tracking.desired = [float(v) for v in desired]
        tracking.actual = [float(v) for v in actual_joints]
        tracking.linear_error = 0.0
        tracking.angular_error = float(np.max(np.abs(desired - actual_joints), initial=0.0))

    def frames_pose(self, mjcf_name: str) -> pin.SE3:
        """The world pose of an MJCF body or site at the current state."""
        self.frames.forward(self._pelvis, self._joints)
        return self.frames.placement(mjcf_name)

    def _pose_tracking(
        self, tracking: task_tracking_t, queue: TrajectoryQueue[pin.SE3], side: str | None
    ) -> None:
        segment = queue.current()
        playing = bool(queue.segments)
        tracking.command_id = 0 if segment is None else segment.command_id
        tracking.active = playing
        tracking.progress = self._progress(segment, playing)
        if side is None:
            reference = self._reference()
            desired = reference * (
                self._pelvis_offset if segment is None else segment.trajectory.final()
            )
            actual = self._poses["Pelvis"]
        else:
            actual = self._poses[f"{side.title()}Sole"]
            desired = actual if segment is None else segment.trajectory.final()
        if segment is not None and segment.kind == task_tracking_t.KIND_SCALAR:
            tracking.kind = task_tracking_t.KIND_SCALAR
            tracking.desired = [float(desired.translation[2])]
            tracking.actual = [float(actual.translation[2])]
            tracking.linear_error = abs(tracking.desired[0] - tracking.actual[0])
            tracking.angular_error = 0.0
            return
        self._fill_pose(tracking, desired, actual)

    def _footstep_tracking(self, tracking: task_tracking_t) -> None:
        command_id, total, done = self._footstep_command
        walking = self._walking()
        tracking.command_id = command_id
        tracking.active = walking
        tracking.progress = 1.0 if not walking else (done / total if total else 0.0)
        if self._footsteps:
            last = self._footsteps[-1]
        elif self._swing is not None:
            last = self._swing[0]
        else:
            last = None
        if last is None:
            actual = self._poses["MidFeetZUp"]
            self._fill_pose(tracking, actual, actual)
            return
        self._fill_pose(tracking, last.sole_pose, self._poses[f"{SIDES[last.side].title()}Sole"])

    @staticmethod
    def _fill_pose(tracking: task_tracking_t, desired: pin.SE3, actual: pin.SE3) -> None:
        tracking.kind = task_tracking_t.KIND_POSE
        tracking.desired = pose_vector(desired)
        tracking.actual = pose_vector(actual)
        tracking.linear_error = float(np.linalg.norm(desired.translation - actual.translation))
        tracking.angular_error = float(
            np.linalg.norm(pin.log3(actual.rotation.T @ desired.rotation))
        )


def _utime(time_s: float) -> int:
    return int(round(time_s * 1e6))


def _check_pelvis_reach(offset: pin.SE3, standing: pin.SE3) -> None:
    delta = offset.translation - standing.translation
    if np.any(delta < PELVIS_REACH_LOWER_M) or np.any(delta > PELVIS_REACH_UPPER_M):
        raise _Refused(
            f"pelvis waypoint out of reach: {np.round(delta, 3).tolist()} m from standing "
            f"(allowed {PELVIS_REACH_LOWER_M.tolist()} to {PELVIS_REACH_UPPER_M.tolist()})"
        )
    tilt_rad = math.acos(float(np.clip(offset.rotation[2, 2], -1.0, 1.0)))
    yaw_rad = abs(math.atan2(offset.rotation[1, 0], offset.rotation[0, 0]))
    if tilt_rad > PELVIS_MAX_TILT_RAD or yaw_rad > PELVIS_MAX_TILT_RAD:
        raise _Refused(f"pelvis waypoint turns more than {PELVIS_MAX_TILT_RAD} rad from the feet")
