"""The controller's whole job between LCM messages: commands in; joint command and status out."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import (
    channels,
    controller_mode_t,
    controller_status_t,
    footstep_list_t,
    footstep_status_t,
    joint_command_t,
    task_status_t,
    task_tracking_t,
)
from robot.command_api.command_parsing import (
    check_footstep_list,
    check_step_reach,
    footstep_request,
)
from robot.command_api.lcm_conversions import (
    orientation_vector,
    pose_message,
    pose_vector,
    vector_message,
)
from robot.command_api.task_names import TASK_NAMES
from robot.control.wholebody.body_part_commands import BodyPartCommands
from robot.control.wholebody.controller_errors import CommandRejectedError, QpFailedError
from robot.control.wholebody.controller_parameters import ControllerParameters
from robot.control.wholebody.robot_state import robot_state_from_message
from robot.control.wholebody.safety_monitor import SafetyMonitor
from robot.control.wholebody.walking_state_machine import (
    Footstep,
    FootstepEvent,
    WalkingStateMachine,
)
from robot.control.wholebody.whole_body_controller import TickResult, WholeBodyController
from robot.model.robot_description import SIDES, RobotDescription
from robot.state.robot_frames import RobotFrames

FloatArray = npt.NDArray[np.float64]

BODY_PART_CHANNELS = {
    channels.CONTROLLER_NECK_TRAJECTORY: "neck",
    channels.CONTROLLER_ARM_TRAJECTORY: "arm",
    channels.CONTROLLER_HAND_POSE_TRAJECTORY: "hand_pose",
    channels.CONTROLLER_CHEST_TRAJECTORY: "chest",
    channels.CONTROLLER_PELVIS_TRAJECTORY: "pelvis",
    channels.CONTROLLER_FOOT_TRAJECTORY: "foot",
    channels.CONTROLLER_HAND_COMMAND: "hand",
    channels.CONTROLLER_GRIPPER_COMMAND: "gripper",
    channels.CONTROLLER_WHOLE_BODY_TRAJECTORY: "whole_body",
}
COMMAND_CHANNELS = (
    *BODY_PART_CHANNELS,
    channels.CONTROLLER_FOOTSTEPS,
    channels.CONTROLLER_MODE,
)
# TASK_STATUS goes out every this many ticks (50 Hz at 500 Hz): far above the behaviors' 30 Hz
TASK_STATUS_EVERY_TICKS = 10
DEFAULT_SWING_HEIGHT_M = 0.08
DEFAULT_SWING_DURATION_S = 0.7
DEFAULT_TRANSFER_DURATION_S = 0.25
# joint damping of the safe mode [N m s/rad]: stiff enough to slow a fall, soft enough to be safe
DAMPING_LEG_SPINE_NM_S_PER_RAD = 30.0
DAMPING_OTHER_NM_S_PER_RAD = 2.0


class CommandOutcome(NamedTuple):
    """Whether a command was taken, and why not."""

    accepted: bool
    reason: str = ""


class ControllerOutput(NamedTuple):
    """The messages of one tick.

    Attributes:
        joint_command: for JOINT_COMMAND, stamped with the state's utime.
        status: for CONTROLLER_STATUS.
        task_status: for TASK_STATUS, every ``TASK_STATUS_EVERY_TICKS`` ticks; else None.
        footstep_events: for FOOTSTEP_STATUS, in order.
    """

    joint_command: joint_command_t
    status: controller_status_t
    task_status: task_status_t | None
    footstep_events: list[footstep_status_t]


class ControllerSession:
    """A whole-body controller with its command API, safety and status, free of I/O.

    ``command`` takes a decoded message from a CONTROLLER_* channel; ``tick`` takes a decoded
    ROBOT_STATE and returns the messages to publish. A fall, a failed QP or a stale state puts
    it in DAMPING with the reason in the status; a WALKING request brings it back when the
    robot stands upright. A refused command changes nothing and is counted and reported.

    Args:
        description: the robot description.
        solver: ``quadprog`` or ``osqp``.
        parameters: controller weights and gains.
        clock: the compute-time clock [s].
    """

    def __init__(
        self,
        description: RobotDescription,
        *,
        solver: str = "quadprog",
        parameters: ControllerParameters | None = None,
        clock: Callable[[], float] | None = None,
    ) -> None:
        self.description = description
        options: dict[str, Any] = {"solver": solver, "parameters": parameters}
        if clock is not None:
            options["clock"] = clock
        self.controller = WholeBodyController(description, **options)
        model = self.controller.model
        soles = {side: model.pose(f"{side.lower()}_sole") for side in SIDES}
        mid = self.controller._mid_feet(soles)
        self.commands = BodyPartCommands(description, mid.actInv(model.pose("pelvis")))
        self.frames = RobotFrames(description)
        self.safety = SafetyMonitor(self.controller.standing_pelvis_height_m)
        self.mode = controller_mode_t.WALKING
        self.mode_reason = "balancing"
        self.commands_rejected = 0
        self.last_rejection = ""
        self.ticks_overrun = 0
        self.ticks = 0
        self._footstep_progress = (0, 0, 0)  # command_id, footsteps, completed
        self._last_result: TickResult | None = None
        self._last_utime: int | None = None
        self._period_s = 0.0
        self._actuator_names = list(description.actuator_joint_names)
        self._poses: dict[str, pin.SE3] = {}
        self._joints = np.array(description.standing_posture, dtype=float)

    # ------------------------------------------------------------------------------ commands

    def command(self, channel: str, message: Any) -> CommandOutcome:
        """Takes a decoded command; a refusal changes nothing and says why."""
        try:
            expected = channels.CHANNEL_TYPES.get(channel)
            if channel not in COMMAND_CHANNELS or expected is None:
                raise CommandRejectedError(
                    f"unknown command channel {channel!r}; known: {', '.join(COMMAND_CHANNELS)}"
                )
            if type(message).__name__ != expected:
                raise CommandRejectedError(
                    f"{channel} carries {expected}, got {type(message).__name__}"
                )
            if channel == channels.CONTROLLER_MODE:
                self._mode_request(message)
            elif self.mode != controller_mode_t.WALKING:
                raise CommandRejectedError(
                    f"the controller is in {_mode_name(self.mode)} ({self.mode_reason}); "
                    "request WALKING first"
                )
            elif not self._poses:
                raise CommandRejectedError("no robot state yet; commands start with the first")
            elif channel == channels.CONTROLLER_FOOTSTEPS:
                self._footsteps(message)
            else:
                self.commands.handle(
                    BODY_PART_CHANNELS[channel], message, self.controller.walking.walking
                )
        except CommandRejectedError as error:
            self.commands_rejected += 1
            self.last_rejection = f"{channel}: {error}"
            return CommandOutcome(False, str(error))
        return CommandOutcome(True)

    def _mode_request(self, message: controller_mode_t) -> None:
        known = (controller_mode_t.WALKING, controller_mode_t.DAMPING, controller_mode_t.STOP)
        if message.mode not in known:
            raise CommandRejectedError(
                f"unknown controller mode {message.mode}; known: WALKING, DAMPING, STOP"
            )
        reason = f"requested: {message.reason}" if message.reason else "requested"
        if message.mode == controller_mode_t.WALKING:
            if self.mode != controller_mode_t.WALKING and (
                self._last_result is None or not self._upright()
            ):
                raise CommandRejectedError("WALKING needs the robot standing upright on both feet")
            if self.mode != controller_mode_t.WALKING:
                self._reset_motion()
            self.mode, self.mode_reason = message.mode, reason
        else:
            self._enter(message.mode, reason)

    def _upright(self) -> bool:
        pelvis = self._poses.get("Pelvis")
        if pelvis is None:
            return False
        heights = [self._poses[f"{s.title()}Sole"].translation[2] for s in SIDES]
        height_m = pelvis.translation[2] - min(heights)
        return bool(height_m > 0.85 * self.controller.standing_pelvis_height_m)

    def _footsteps(self, message: footstep_list_t) -> None:
        if self.commands.lifted is not None:
            raise CommandRejectedError("footsteps are refused while a foot trajectory is active")
        override = check_footstep_list(message)
        walking = self.controller.walking
        stance = {side: pin.SE3(self._poses[f"{side.title()}Sole"]) for side in SIDES}
        if walking.swing_footstep is not None:
            stance[walking.swing_footstep.side] = walking.swing_footstep.sole_pose
        for queued in [] if override else walking.queue:
            stance[queued.side] = queued.sole_pose
        planned = []
        for index, step in enumerate(message.footsteps):
            side, pose, swing_duration_s, swing_height_m = footstep_request(step, index)
            swing_s = next(
                (d for d in (swing_duration_s, message.swing_duration_s) if d > 0.0),
                DEFAULT_SWING_DURATION_S,
            )
            height_m = next(
                (h for h in (swing_height_m, message.swing_height_m) if h > 0.0),
                DEFAULT_SWING_HEIGHT_M,
            )
            check_step_reach(pose, stance[SIDES[1 - SIDES.index(side)]], f"footstep {index}")
            stance[side] = pose
            planned.append(
                Footstep(
                    int(message.command_id),
                    index,
                    int(step.footstep_id),
                    side,
                    pose,
                    swing_s,
                    height_m,
                    message.transfer_duration_s or DEFAULT_TRANSFER_DURATION_S,
                    message.final_transfer_duration_s or DEFAULT_TRANSFER_DURATION_S,
                )
            )
        walking.enqueue(planned, override)
        command_id, total, done = self._footstep_progress
        if override or command_id != message.command_id:
            total, done = 0, 0
        self._footstep_progress = (int(message.command_id), total + len(planned), done)

    # ---------------------------------------------------------------------------------- tick

    def tick(self, state_message: Any) -> ControllerOutput:
        """The messages answering one decoded ROBOT_STATE.

        Raises:
            ControllerError: the state message is unusable (it is dropped; nothing changes).
        """
        state = robot_state_from_message(state_message, self.description)
        if self._last_utime is not None:
            self._period_s = (state.utime - self._last_utime) * 1e-6
        self._last_utime = state.utime
        pelvis = pin.XYZQUATToSE3(state.q[:7])
        self._joints = state.q[7:]
        self._poses = self.frames.poses_in_world(pelvis, self._joints)
        self.commands.observe(state.time_s, self._joints, self._poses)
        stale = self.safety.stale(state.utime)
        if stale and self.mode == controller_mode_t.WALKING:
            self._damp(stale)
        events: list[FootstepEvent] = []
        if self.mode == controller_mode_t.WALKING:
            targets = self.commands.targets(state.time_s)
            try:
                result = self.controller.tick(state, targets)
            except QpFailedError as error:
                self._damp(f"QP failed: {error}")
            else:
                self._last_result = result
                events = self.controller.walking.take_events()
                heights = np.array([self._poses[f"{s.title()}Sole"].translation[2] for s in SIDES])
                fall = self.safety.fall(
                    pelvis, heights, result.balance.icp_xy, result.support_hull_xy
                )
                if fall:
                    self._damp(fall)
                elif result.timing.total_s > self._period_s > 0.0:
                    self.ticks_overrun += 1
        for event in events:
            if event.status == footstep_status_t.COMPLETED:
                command_id, total, done = self._footstep_progress
                if command_id == event.footstep.command_id:
                    self._footstep_progress = (command_id, total, done + 1)
        report = self.ticks % TASK_STATUS_EVERY_TICKS == 0 or bool(events)
        self.ticks += 1
        return ControllerOutput(
            self._joint_command(state.utime, state.v[6:]),
            self._status(state.utime),
            self._task_status(state.utime, state.time_s) if report else None,
            [_footstep_message(event) for event in events],
        )

    def _reset_motion(self) -> None:
        # every trajectory stops where it is and walking starts over from standing
        self.commands.clear()
        self.controller.walking = WalkingStateMachine(self.controller.omega_per_s)

    def _enter(self, mode: int, reason: str) -> None:
        self._reset_motion()
        self.mode, self.mode_reason = mode, reason

    def _damp(self, reason: str) -> None:
        self._enter(controller_mode_t.DAMPING, reason)

    def state_lost(self, silent_s: float) -> joint_command_t:
        """DAMPING because ROBOT_STATE went silent; the damping command for the next tick.

        Args:
            silent_s: how long no state has come [s].
        """
        self._damp(f"stale state: no ROBOT_STATE for {silent_s:.2f} s")
        period_us = max(int(round(self._period_s * 1e6)), 1)
        return self.damping_command((self._last_utime or 0) + period_us)

    @property
    def controller_result(self) -> TickResult | None:
        """The latest tick the controller balanced (its timing included), or None."""
        return self._last_result

    def damping_command(self, utime: int) -> joint_command_t:
        """Joint damping only: what the drives get in DAMPING, or when the state goes silent."""
        message = self._empty_command(utime)
        legs = set(
            self.description.joint_group("left_leg")
            + self.description.joint_group("right_leg")
            + self.description.joint_group("spine")
        )
        message.kd = [
            DAMPING_LEG_SPINE_NM_S_PER_RAD if name in legs else DAMPING_OTHER_NM_S_PER_RAD
            for name in self._actuator_names
        ]
        return message

    def _empty_command(self, utime: int) -> joint_command_t:
        count = len(self._actuator_names)
        message = joint_command_t()
        message.utime = utime
        message.num_joints = count
        message.joint_names = list(self._actuator_names)
        message.torque = [0.0] * count
        message.position = [0.0] * count
        message.velocity = [0.0] * count
        message.kp = [0.0] * count
        message.kd = [0.0] * count
        return message

    def _joint_command(self, utime: int, velocities: FloatArray) -> joint_command_t:
        if self.mode == controller_mode_t.DAMPING:
            return self.damping_command(utime)
        message = self._empty_command(utime)
        if self.mode == controller_mode_t.WALKING and self._last_result is not None:
            message.torque = [float(t) for t in self._last_result.torques_nm]
        return message

    # -------------------------------------------------------------------------------- status

    def _status(self, utime: int) -> controller_status_t:
        message = controller_status_t()
        message.utime = utime
        message.mode = self.mode
        message.mode_reason = self.mode_reason
        walking = self.controller.walking
        message.walking_state = walking.phase
        swing = walking.swing_footstep
        message.support_side = (
            controller_status_t.SUPPORT_BOTH
            if swing is None
            else (
                controller_status_t.SUPPORT_RIGHT
                if swing.side == "LEFT"
                else controller_status_t.SUPPORT_LEFT
            )
        )
        message.footsteps_remaining = len(walking.queue) + (swing is not None)
        message.current_footstep_id = 0 if swing is None else swing.footstep_id
        result = self._last_result
        zero = vector_message(np.zeros(3))
        message.capture_point_desired = zero
        message.capture_point_actual = zero
        message.cmp_desired = zero
        message.qp_ok = self.mode == controller_mode_t.WALKING and result is not None
        message.qp_solver = self.controller.solver.name
        message.qp_setup_time_s = 0.0
        message.qp_solve_time_s = 0.0
        message.tick_compute_time_s = 0.0
        if result is not None:
            ground_z = float(
                np.mean([self._poses[f"{s.title()}Sole"].translation[2] for s in SIDES])
            )
            balance = result.balance
            message.capture_point_desired = vector_message(
                np.array([*balance.reference.icp_xy, ground_z])
            )
            message.capture_point_actual = vector_message(np.array([*balance.icp_xy, ground_z]))
            message.cmp_desired = vector_message(np.array([*balance.cmp_xy, ground_z]))
            timing = result.timing
            message.qp_setup_time_s = timing.model_s + timing.assembly_s
            message.qp_solve_time_s = timing.solve_s
            message.tick_compute_time_s = timing.total_s
        message.tick_period_s = self._period_s
        message.ticks_overrun = self.ticks_overrun
        message.commands_rejected = self.commands_rejected
        message.last_rejection = self.last_rejection
        return message

    def _task_status(self, utime: int, now_s: float) -> task_status_t:
        message = task_status_t()
        message.utime = utime
        message.tasks = [self._tracking(name, now_s) for name in TASK_NAMES]
        message.num_tasks = len(message.tasks)
        return message

    def _tracking(self, name: str, now_s: float) -> task_tracking_t:
        tracking = task_tracking_t()
        tracking.task_name = name
        commands = self.commands
        if name == "footsteps":
            self._footstep_tracking(tracking)
        elif name == "pelvis":
            queue = commands.pelvis_queue
            self._segment_header(tracking, queue, now_s)
            segment = queue.current()
            mid = commands._mid_feet()
            offset = commands.pelvis_offset if segment is None else segment.trajectory.final()
            standing = commands.standing_pelvis_in_mid_feet
            desired = mid * pin.SE3(offset.rotation, standing.translation + offset.translation)
            actual = self._poses["Pelvis"]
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
            actual = self._poses[f"{side.title()}Sole"]
            lifted = commands.lifted if commands.lifted and commands.lifted.side == side else None
            if lifted is None:
                tracking.active, tracking.progress, tracking.command_id = False, 1.0, 0
                _fill_pose(tracking, actual, actual)
            else:
                self._segment_header(tracking, lifted.queue, now_s)
                segment = lifted.queue.current()
                desired = actual if segment is None else segment.trajectory.final()
                _fill_pose(tracking, desired, actual)
        elif name in ("left_arm", "right_arm") and (
            commands.palm_queues[name.split("_")[0].upper()].current() is not None
        ):
            side = name.split("_")[0].upper()
            queue = commands.palm_queues[side]
            self._segment_header(tracking, queue, now_s)
            segment = queue.current()
            assert segment is not None
            control = commands.palm_control_frames.get(side, pin.SE3.Identity())
            actual = self._poses[f"{side.title()}Palm"] * control
            _fill_pose(tracking, segment.trajectory.final(), actual)
        elif name == "spine" and commands.chest_queue.current() is not None:
            queue = commands.chest_queue
            self._segment_header(tracking, queue, now_s)
            segment = queue.current()
            assert segment is not None
            desired_rotation = segment.trajectory.final().rotation
            actual_rotation = self._poses["Chest"].rotation
            tracking.kind = task_tracking_t.KIND_ORIENTATION
            tracking.desired = orientation_vector(desired_rotation)
            tracking.actual = orientation_vector(actual_rotation)
            tracking.linear_error = 0.0
            tracking.angular_error = float(
                np.linalg.norm(pin.log3(actual_rotation.T @ desired_rotation))
            )
        else:
            queue = commands.joint_queues[name]
            self._segment_header(tracking, queue, now_s)
            segment = queue.current()
            if segment is not None:
                indices = list(segment.joint_indices)
                desired_joints = segment.trajectory.final()
            else:
                group = name if name in self.description.joint_groups else None
                indices = list(self.description.joint_indices(group)) if group else []
                desired_joints = commands.hold[indices]
            actual_joints = self._joints[indices]
            tracking.kind = task_tracking_t.KIND_JOINTS
            tracking.desired = [float(v) for v in desired_joints]
            tracking.actual = [float(v) for v in actual_joints]
            tracking.linear_error = 0.0
            tracking.angular_error = float(
                np.max(np.abs(desired_joints - actual_joints), initial=0.0)
            )
        tracking.dimension = len(tracking.desired)
        return tracking

    def _segment_header(self, tracking: task_tracking_t, queue: Any, now_s: float) -> None:
        segment = queue.current()
        playing = bool(queue.segments)
        tracking.command_id = 0 if segment is None else int(segment.command_id)
        tracking.active = playing and self.mode == controller_mode_t.WALKING
        if segment is None or not playing:
            tracking.progress = 1.0
            return
        trajectory = segment.trajectory
        duration_s = trajectory.end_time_s - trajectory.start_time_s
        tracking.progress = (
            1.0
            if duration_s <= 0.0
            else float(np.clip((now_s - trajectory.start_time_s) / duration_s, 0.0, 1.0))
        )

    def _footstep_tracking(self, tracking: task_tracking_t) -> None:
        command_id, total, done = self._footstep_progress
        walking = self.controller.walking
        tracking.command_id = command_id
        tracking.active = walking.walking
        tracking.progress = 1.0 if not walking.walking else (done / total if total else 0.0)
        last = walking.queue[-1] if walking.queue else walking.swing_footstep
        if last is None:
            pose = self._poses["MidFeetZUp"]
            _fill_pose(tracking, pose, pose)
            return
        _fill_pose(tracking, last.sole_pose, self._poses[f"{last.side.title()}Sole"])


def _fill_pose(tracking: task_tracking_t, desired: pin.SE3, actual: pin.SE3) -> None:
    tracking.kind = task_tracking_t.KIND_POSE
    tracking.desired = pose_vector(desired)
    tracking.actual = pose_vector(actual)
    tracking.linear_error = float(np.linalg.norm(desired.translation - actual.translation))
    tracking.angular_error = float(np.linalg.norm(pin.log3(actual.rotation.T @ desired.rotation)))


def _footstep_message(event: FootstepEvent) -> footstep_status_t:
    message = footstep_status_t()
    message.utime = int(round(event.time_s * 1e6))
    message.status = event.status
    message.command_id = event.footstep.command_id
    message.footstep_index = event.footstep.index
    message.footstep_id = event.footstep.footstep_id
    message.side = SIDES.index(event.footstep.side)
    message.desired_sole_pose = pose_message(event.footstep.sole_pose)
    message.actual_sole_pose = pose_message(event.actual_sole_pose)
    return message


def _mode_name(mode: int) -> str:
    return {0: "WALKING", 1: "DAMPING", 2: "STOP"}.get(mode, str(mode))


__all__ = ["COMMAND_CHANNELS", "CommandOutcome", "ControllerOutput", "ControllerSession"]
