"""Body-part commands into trajectories, the same for every robot, and their targets per tick.

Joint trajectories (neck, arms, spine, dexterous hand, gripper, whole body) and task-space
trajectories (palms, chest orientation, pelvis, a single foot) start at the state of the tick
the command arrives on; their frames (``frame_name``) are resolved then. A finished palm
trajectory keeps holding its last pose relative to the chest until the arm gets a joint command.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import (
    arm_trajectory_t,
    chest_trajectory_t,
    dexterous_hand_command_t,
    foot_trajectory_t,
    gripper_command_t,
    hand_pose_trajectory_t,
    neck_trajectory_t,
    pelvis_trajectory_t,
    task_tracking_t,
    whole_body_trajectory_t,
)
from robot.command_api.body_part_targets import (
    BodyPartTargets,
    PalmAxisWeights,
    PoseTarget,
)
from robot.command_api.command_checks import (
    is_override,
    matrix,
    side_name,
    sized,
    waypoint_times,
)
from robot.command_api.command_errors import CommandRejectedError, OutOfReachError
from robot.command_api.command_limits import COMMAND_LIMITS, CommandLimits
from robot.command_api.command_parsing import (
    gripper_slides,
    hand_command,
    trajectory_frame,
    whole_body_command,
)
from robot.command_api.hand_motion_durations import (
    gripper_trajectory_duration_s,
    hand_trajectory_duration_s,
)
from robot.command_api.lcm_conversions import (
    check_finite,
    rotation_from_quaternion,
    se3_from_pose,
)
from robot.command_api.trajectories import (
    JointTrajectory,
    PoseTrajectory,
    Segment,
    TrajectoryQueue,
)
from robot.model.robot_description import SIDES, RobotDescription
from robot.model.robot_frames import mid_feet_z_up

FloatArray = npt.NDArray[np.float64]

JOINT_GROUPS = ("neck", "left_arm", "right_arm", "spine", "left_hand", "right_gripper")
# central differences of the trajectories give the feed-forward velocity [s]
VELOCITY_STEP_S = 0.005


@dataclass
class _LiftedFoot:
    side: str
    queue: TrajectoryQueue[pin.SE3] = field(default_factory=TrajectoryQueue)
    load_at_end: bool = True


class BodyPartIntake:
    """The accepted body-part commands of a robot and the targets they give.

    Args:
        description: the robot description.
        standing_pelvis_in_mid_feet: the pelvis pose over the mid-feet frame when standing.
        limits: what is accepted, and the defaults.
    """

    def __init__(
        self,
        description: RobotDescription,
        standing_pelvis_in_mid_feet: pin.SE3,
        limits: CommandLimits = COMMAND_LIMITS,
    ) -> None:
        self.description = description
        self.limits = limits
        self.standing_pelvis_in_mid_feet = pin.SE3(standing_pelvis_in_mid_feet)
        self.lower = np.asarray(description.position_lower, dtype=float)
        self.upper = np.asarray(description.position_upper, dtype=float)
        self.hold = np.array(description.standing_posture, dtype=float)
        self.joint_queues: dict[str, TrajectoryQueue[FloatArray]] = {
            name: TrajectoryQueue() for name in (*JOINT_GROUPS, "whole_body")
        }
        self.palm_queues: dict[str, TrajectoryQueue[pin.SE3]] = {
            side: TrajectoryQueue() for side in SIDES
        }
        self.palm_control_frames: dict[str, pin.SE3] = {}
        self.palm_axis_weights: dict[str, PalmAxisWeights] = {}
        self.palm_holds_in_chest: dict[str, pin.SE3] = {}
        self.chest_queue: TrajectoryQueue[pin.SE3] = TrajectoryQueue()
        # a spine joint command keeps the spine in joint space until a chest orientation
        self.spine_in_joint_space = False
        self.pelvis_queue: TrajectoryQueue[pin.SE3] = TrajectoryQueue()
        self.pelvis_offset = pin.SE3.Identity()
        self.lifted: _LiftedFoot | None = None
        # none until a gripper command sets one: the motor's own effort limit bounds the slides
        self.gripper_force_limit_n = math.inf
        self.now_s = 0.0
        self.joints = self.hold.copy()
        self.poses: dict[str, pin.SE3] = {}

    # ------------------------------------------------------------------------------- state

    def observe(self, now_s: float, joints: FloatArray, poses: Mapping[str, pin.SE3]) -> None:
        """The robot at the latest tick: joint positions and ``ROBOT_FRAME_NAMES`` poses."""
        self.now_s = now_s
        self.joints = np.asarray(joints, dtype=float)
        self.poses = dict(poses)

    def frame(self, frame_name: str) -> pin.SE3:
        """The world pose of a trajectory frame: ``world`` or a robot frame, any spelling."""
        return trajectory_frame(frame_name, self.poses)

    def mid_feet(self) -> pin.SE3:
        return mid_feet_z_up(self.poses["LeftSole"], self.poses["RightSole"])

    def _pelvis_offset_of(self, mid: pin.SE3, pelvis_in_world: pin.SE3) -> pin.SE3:
        # the pelvis relative to its standing pose over the mid-feet frame
        in_mid = mid.actInv(pelvis_in_world)
        return pin.SE3(
            in_mid.rotation, in_mid.translation - self.standing_pelvis_in_mid_feet.translation
        )

    # ---------------------------------------------------------------------------- commands

    def handle(self, kind: str, message: Any, walking: bool) -> None:
        """Takes one decoded command of a body part.

        Args:
            kind: ``neck``, ``arm``, ``hand_pose``, ``chest``, ``pelvis``, ``foot``, ``hand``,
                ``gripper`` or ``whole_body``.
            message: the decoded message.
            walking: footsteps are queued or in progress.

        Raises:
            CommandRejectedError: the command is malformed or cannot be done; nothing changed.
        """
        getattr(self, f"_{kind}")(message, walking)

    def _neck(self, message: neck_trajectory_t, walking: bool) -> None:
        times_s = waypoint_times(message.num_waypoints, message.time_s, "neck")
        yaw = sized(message.yaw, message.num_waypoints, "neck yaw")
        pitch = sized(message.pitch, message.num_waypoints, "neck pitch")
        self._play_joints("neck", message, times_s, np.column_stack([yaw, pitch]))

    def _arm(self, message: arm_trajectory_t, walking: bool) -> None:
        side = side_name(message.side, "arm")
        times_s = waypoint_times(message.num_waypoints, message.time_s, "arm")
        positions = matrix(message.positions, message.num_waypoints, 7, "arm positions")
        self._play_joints(f"{side.lower()}_arm", message, times_s, positions)
        self.palm_queues[side].clear()
        self.palm_queues[side].last = None
        self.palm_holds_in_chest.pop(side, None)

    def _hand_pose(self, message: hand_pose_trajectory_t, walking: bool) -> None:
        side = side_name(message.side, "hand pose")
        waypoints = sized(message.waypoints, message.num_waypoints, "hand pose")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "hand pose")
        frame = self.frame(message.frame_name)
        control = se3_from_pose(message.control_frame, "control frame")
        axis_weights = []
        for name, weights in (
            ("position", message.position_weights),
            ("orientation", message.orientation_weights),
        ):
            check_finite(f"{name} weights", weights.x, weights.y, weights.z)
            # per axis of the trajectory frame: < 0 the default, 0 free, > 0 that multiple
            axis_weights.append(
                np.array([1.0 if w < 0.0 else w for w in (weights.x, weights.y, weights.z)])
            )
        targets = [frame * se3_from_pose(w.pose, "hand pose waypoint") for w in waypoints]
        palm = self.poses[f"{side.title()}Palm"]
        for target in targets:
            reach_m = float(np.linalg.norm(target.translation - self.poses["Chest"].translation))
            if reach_m > self.limits.palm_reach_m:
                raise OutOfReachError(
                    f"{side} palm waypoint {reach_m:.2f} m from the chest is out of reach "
                    f"(at most {self.limits.palm_reach_m} m)",
                    f"{side.lower()}_arm",
                    target,
                )
        override = is_override(message.execution_mode)
        queue = self.palm_queues[side]
        if override or not queue.segments:
            start_s, start = self.now_s, palm * control
        else:
            start_s, start = queue.queue_start_s(self.now_s), queue.segments[-1].trajectory.final()
        trajectory = PoseTrajectory(start_s, start, times_s, tuple(targets))
        segment: Segment[pin.SE3] = Segment(
            message.command_id, trajectory, task_tracking_t.KIND_POSE, control_frame=control
        )
        queue.override(segment) if override else queue.queue(segment)
        self.palm_control_frames[side] = control
        self.palm_axis_weights[side] = PalmAxisWeights(frame.rotation.copy(), *axis_weights)
        self.palm_holds_in_chest.pop(side, None)

    def _chest(self, message: chest_trajectory_t, walking: bool) -> None:
        if message.mode == chest_trajectory_t.MODE_JOINTS:
            times_s = waypoint_times(message.num_joint_waypoints, message.joint_time_s, "chest")
            positions = matrix(message.joint_positions, message.num_joint_waypoints, 3, "spine")
            self._play_joints("spine", message, times_s, positions)
            self.chest_queue.clear()
            self.chest_queue.last = None
            self.spine_in_joint_space = True
            return
        if message.mode != chest_trajectory_t.MODE_ORIENTATION:
            raise CommandRejectedError(
                f"unknown chest mode {message.mode}; known: MODE_JOINTS, MODE_ORIENTATION"
            )
        waypoints = sized(message.orientation_waypoints, message.num_orientation_waypoints, "chest")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "chest")
        frame = self.frame(message.frame_name)
        heading = self.mid_feet().rotation
        targets = []
        for w in waypoints:
            rotation = frame.rotation @ rotation_from_quaternion(w.orientation, "chest orientation")
            tilt_rad = math.acos(float(np.clip((heading.T @ rotation)[2, 2], -1.0, 1.0)))
            if tilt_rad > self.limits.chest_max_tilt_rad:
                raise OutOfReachError(
                    f"chest orientation tilts more than {self.limits.chest_max_tilt_rad} rad "
                    "from upright; the spine cannot",
                    "spine",
                    pin.SE3(rotation, self.poses["Chest"].translation),
                )
            targets.append(pin.SE3(rotation, np.zeros(3)))
        override = is_override(message.execution_mode)
        queue = self.chest_queue
        start = pin.SE3(self.poses["Chest"].rotation, np.zeros(3))
        if not override and queue.segments:
            start = queue.segments[-1].trajectory.final()
        start_s = self.now_s if override else queue.queue_start_s(self.now_s)
        segment: Segment[pin.SE3] = Segment(
            message.command_id,
            PoseTrajectory(start_s, start, times_s, tuple(targets)),
            task_tracking_t.KIND_ORIENTATION,
        )
        queue.override(segment) if override else queue.queue(segment)
        self.spine_in_joint_space = False

    def _pelvis(self, message: pelvis_trajectory_t, walking: bool) -> None:
        if message.mode not in (pelvis_trajectory_t.MODE_POSE, pelvis_trajectory_t.MODE_HEIGHT):
            raise CommandRejectedError(
                f"unknown pelvis mode {message.mode}; known: MODE_POSE, MODE_HEIGHT"
            )
        waypoints = sized(message.waypoints, message.num_waypoints, "pelvis")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "pelvis")
        frame = self.frame(message.frame_name)
        mid = self.mid_feet()
        override = is_override(message.execution_mode)
        queue = self.pelvis_queue
        previous = (
            pin.SE3(self.pelvis_offset)
            if override or not queue.segments
            else queue.segments[-1].trajectory.final()
        )
        offsets = []
        for waypoint in waypoints:
            in_world = frame * se3_from_pose(waypoint.pose, "pelvis waypoint")
            offset = self._pelvis_offset_of(mid, in_world)
            if message.mode == pelvis_trajectory_t.MODE_HEIGHT:
                offset = pin.SE3(previous.rotation, previous.translation.copy())
                offset.translation[2] = (
                    in_world.translation[2]
                    - mid.translation[2]
                    - self.standing_pelvis_in_mid_feet.translation[2]
                )
            _check_pelvis_offset(offset, self.limits, in_world)
            offsets.append(offset)
            previous = offset
        start = pin.SE3(self.pelvis_offset) if override or not queue.segments else previous
        start_s = self.now_s if override else queue.queue_start_s(self.now_s)
        kind = (
            task_tracking_t.KIND_SCALAR
            if message.mode == pelvis_trajectory_t.MODE_HEIGHT
            else task_tracking_t.KIND_POSE
        )
        segment: Segment[pin.SE3] = Segment(
            message.command_id, PoseTrajectory(start_s, start, times_s, tuple(offsets)), kind
        )
        queue.override(segment) if override else queue.queue(segment)

    def _foot(self, message: foot_trajectory_t, walking: bool) -> None:
        side = side_name(message.side, "foot")
        if walking:
            raise CommandRejectedError("foot trajectories are refused while walking")
        if self.lifted is not None and self.lifted.side != side:
            raise CommandRejectedError(
                f"cannot lift the {side} foot: the {self.lifted.side} foot is lifted"
            )
        other = SIDES[1 - SIDES.index(side)]
        waypoints = sized(message.waypoints, message.num_waypoints, "foot")
        times_s = waypoint_times(len(waypoints), [w.time_s for w in waypoints], "foot")
        frame = self.frame(message.frame_name)
        poses = [frame * se3_from_pose(w.pose, "foot waypoint") for w in waypoints]
        support = self.poses[f"{other.title()}Sole"]
        for pose in poses:
            distance_m = float(np.linalg.norm(pose.translation[:2] - support.translation[:2]))
            below_m = float(support.translation[2] - pose.translation[2])
            limits = self.limits
            if distance_m > limits.foot_max_distance_m or below_m > limits.foot_below_tolerance_m:
                raise OutOfReachError(
                    f"{side} foot waypoint out of reach: {distance_m:.2f} m from the {other} "
                    f"foot and {below_m:.2f} m below it (at most {limits.foot_max_distance_m} m "
                    f"away, {limits.foot_below_tolerance_m} m below)",
                    f"{side.lower()}_foot",
                    pose,
                )
        lifted = self.lifted or _LiftedFoot(side)
        override = is_override(message.execution_mode)
        if override or not lifted.queue.segments:
            # a foot on the ground first waits for the weight to move onto the other foot
            delay_s = self.limits.weight_shift_s if self.lifted is None else 0.0
            start_s, start = self.now_s + delay_s, self.poses[f"{side.title()}Sole"]
        else:
            start_s = lifted.queue.queue_start_s(self.now_s)
            start = lifted.queue.segments[-1].trajectory.final()
        segment: Segment[pin.SE3] = Segment(
            message.command_id,
            PoseTrajectory(start_s, pin.SE3(start), times_s, tuple(poses)),
            task_tracking_t.KIND_POSE,
        )
        lifted.queue.override(segment) if override else lifted.queue.queue(segment)
        lifted.load_at_end = bool(message.load_at_end)
        self.lifted = lifted

    def _hand(self, message: dexterous_hand_command_t, walking: bool) -> None:
        command = hand_command(message, self.description)
        velocities = command.velocities
        indices = list(self.description.joint_indices("left_hand"))
        lower, upper = self.lower[indices], self.upper[indices]
        start = self.joints[indices]
        if command.mode == dexterous_hand_command_t.MODE_VELOCITY:
            # run each joint at its velocity to its limit
            target = np.where(velocities > 0.0, upper, np.where(velocities < 0.0, lower, start))
            speeds = np.where(np.abs(velocities) > 0.0, np.abs(velocities), 1.0)
            duration_s = float(np.max(np.abs(target - start) / speeds))
        else:
            target = np.clip(command.positions, lower, upper)
            duration_s = hand_trajectory_duration_s(start, target, velocities, self.limits)
        trajectory = JointTrajectory(self.now_s, start, (duration_s,), target[np.newaxis, :])
        self.joint_queues["left_hand"].override(
            Segment(
                message.command_id,
                trajectory,
                task_tracking_t.KIND_JOINTS,
                joint_indices=tuple(indices),
            )
        )

    def _gripper(self, message: gripper_command_t, walking: bool) -> None:
        target = gripper_slides(message, self.description)
        indices = list(self.description.joint_indices("right_gripper"))
        start = self.joints[indices]
        duration_s = gripper_trajectory_duration_s(start, target, self.limits)
        trajectory = JointTrajectory(self.now_s, start, (duration_s,), target[np.newaxis, :])
        self.joint_queues["right_gripper"].override(
            Segment(
                message.command_id,
                trajectory,
                task_tracking_t.KIND_JOINTS,
                joint_indices=tuple(indices),
            )
        )
        self.gripper_force_limit_n = float(message.force_limit)

    def _whole_body(self, message: whole_body_trajectory_t, walking: bool) -> None:
        if walking:
            raise CommandRejectedError("whole-body trajectories are refused while walking")
        command = whole_body_command(message, self.description)
        if command.stop:
            self.joint_queues["whole_body"].clear()
            self.pelvis_queue.clear()
            return
        offsets = []
        if command.pelvis_poses:
            frame = self.frame(message.frame_name)
            mid = self.mid_feet()
            for pose in command.pelvis_poses:
                offset = self._pelvis_offset_of(mid, frame * pose)
                _check_pelvis_offset(offset, self.limits, frame * pose)
                offsets.append(offset)
        if set(self.description.joint_indices("spine")) & set(command.joint_indices):
            self.chest_queue.clear()
            self.chest_queue.last = None
            self.spine_in_joint_space = True
        # balance keeps the feet where they are, so the recording's leg joints are not replayed
        self._play_joints(
            "whole_body",
            message,
            command.times_s,
            command.positions,
            joint_indices=command.joint_indices,
        )
        if offsets:
            start = pin.SE3(self.pelvis_offset)
            segment: Segment[pin.SE3] = Segment(
                message.command_id,
                PoseTrajectory(self.now_s, start, command.times_s, tuple(offsets)),
                task_tracking_t.KIND_POSE,
            )
            self.pelvis_queue.override(segment)

    def _play_joints(
        self,
        group: str,
        message: Any,
        times_s: tuple[float, ...],
        positions: FloatArray,
        joint_indices: tuple[int, ...] | None = None,
    ) -> None:
        indices = self.description.joint_indices(group) if joint_indices is None else joint_indices
        check_finite(f"{group} positions", *positions.ravel())
        clamped = np.clip(positions, self.lower[list(indices)], self.upper[list(indices)])
        queue = self.joint_queues[group]
        override = is_override(message.execution_mode)
        tail = queue.segments[-1] if queue.segments else None
        if override or tail is None or tail.joint_indices != indices:
            start_s, start = self.now_s, self.joints[list(indices)]
        else:
            start_s, start = queue.queue_start_s(self.now_s), tail.trajectory.final()
        segment = Segment(
            message.command_id,
            JointTrajectory(start_s, start, times_s, clamped),
            task_tracking_t.KIND_JOINTS,
            joint_indices=indices,
        )
        queue.override(segment) if override else queue.queue(segment)

    def clear(self) -> None:
        """Stops every trajectory where it is (entering damping or stop)."""
        for queue in self.joint_queues.values():
            queue.clear()
        for palm in self.palm_queues.values():
            palm.clear()
        self.chest_queue.clear()
        self.pelvis_queue.clear()
        self.palm_holds_in_chest.clear()
        self.lifted = None

    # ----------------------------------------------------------------------------- targets

    def targets(self, now_s: float) -> BodyPartTargets:
        """What the body parts should do at ``now_s``; finished trajectories hold their end."""
        positions = self.hold
        velocities = np.zeros_like(positions)
        for name in (*JOINT_GROUPS, "whole_body"):
            queue = self.joint_queues[name]
            value = queue.advance(now_s)
            if value is None:
                continue
            segment = queue.segments[0] if queue.segments else queue.last
            assert segment is not None
            indices = list(segment.joint_indices)
            positions[indices] = value
            if queue.segments:
                velocities[indices] = _rate(segment.trajectory, now_s)
        palms: dict[str, PoseTarget] = {}
        chest = self.poses.get("Chest")
        for side, queue in self.palm_queues.items():
            value = queue.advance(now_s)
            if queue.segments and value is not None:
                palms[side] = PoseTarget(value, _pose_rate(queue.segments[0].trajectory, now_s))
            elif value is not None and chest is not None:
                self.palm_holds_in_chest[side] = chest.actInv(value)
            if side not in palms and side in self.palm_holds_in_chest and chest is not None:
                palms[side] = PoseTarget(chest * self.palm_holds_in_chest[side], np.zeros(6))
        chest_value = self.chest_queue.advance(now_s)
        chest_orientation = None
        if chest_value is not None:
            chest_orientation = chest_value.rotation
        elif self.chest_queue.last is not None:
            chest_orientation = self.chest_queue.last.trajectory.final().rotation
        pelvis_value = self.pelvis_queue.advance(now_s)
        if pelvis_value is not None:
            self.pelvis_offset = pelvis_value
        lifted_side, lifted_target = None, None
        if self.lifted is not None:
            lifted_side = self.lifted.side
            queue = self.lifted.queue
            value = queue.advance(now_s)
            if value is not None:
                velocity = (
                    _pose_rate(queue.segments[0].trajectory, now_s)
                    if queue.segments
                    else np.zeros(6)
                )
                lifted_target = PoseTarget(value, velocity)
            elif queue.last is not None:
                lifted_target = PoseTarget(queue.last.trajectory.final(), np.zeros(6))
            if not queue.segments and queue.last is not None and self.lifted.load_at_end:
                self.lifted = None
                lifted_side, lifted_target = None, None
        return BodyPartTargets(
            positions.copy(),
            velocities,
            palms,
            dict(self.palm_control_frames),
            dict(self.palm_axis_weights),
            chest_orientation,
            pin.SE3(self.pelvis_offset),
            lifted_side,
            lifted_target,
            self.gripper_force_limit_n,
            self.spine_in_joint_space,
        )


def _rate(trajectory: Any, now_s: float) -> FloatArray:
    after = trajectory.sample(now_s + VELOCITY_STEP_S)
    before = trajectory.sample(max(now_s - VELOCITY_STEP_S, trajectory.start_time_s))
    span_s = now_s + VELOCITY_STEP_S - max(now_s - VELOCITY_STEP_S, trajectory.start_time_s)
    return np.asarray((after - before) / span_s, dtype=float)


def _pose_rate(trajectory: Any, now_s: float) -> FloatArray:
    start_s = max(now_s - VELOCITY_STEP_S, trajectory.start_time_s)
    before = trajectory.sample(start_s)
    after = trajectory.sample(now_s + VELOCITY_STEP_S)
    span_s = now_s + VELOCITY_STEP_S - start_s
    linear = (after.translation - before.translation) / span_s
    angular = before.rotation @ pin.log3(before.rotation.T @ after.rotation) / span_s
    return np.concatenate([linear, angular])


def _check_pelvis_offset(offset: pin.SE3, limits: CommandLimits, in_world: pin.SE3) -> None:
    delta = offset.translation
    lower, upper = np.array(limits.pelvis_reach_lower_m), np.array(limits.pelvis_reach_upper_m)
    if np.any(delta < lower) or np.any(delta > upper):
        raise OutOfReachError(
            f"pelvis waypoint out of reach: {np.round(delta, 3).tolist()} m from standing "
            f"(allowed {list(limits.pelvis_reach_lower_m)} to {list(limits.pelvis_reach_upper_m)})",
            "pelvis",
            in_world,
        )
    tilt_rad = math.acos(float(np.clip(offset.rotation[2, 2], -1.0, 1.0)))
    yaw_rad = abs(math.atan2(offset.rotation[1, 0], offset.rotation[0, 0]))
    if tilt_rad > limits.pelvis_max_turn_rad or yaw_rad > limits.pelvis_max_turn_rad:
        raise OutOfReachError(
            f"pelvis waypoint turns more than {limits.pelvis_max_turn_rad} rad from the feet",
            "pelvis",
            in_world,
        )
