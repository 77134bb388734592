"""The controller's whole job between LCM messages: commands in; joint command and status out."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import (
    controller_mode_t,
    controller_status_t,
    footstep_status_t,
    joint_command_t,
    task_status_t,
)
from robot.command_api.command_intake import (
    COMMAND_CHANNELS,
    CommandIntake,
    CommandOutcome,
)
from robot.command_api.command_limits import COMMAND_LIMITS, CommandLimits
from robot.command_api.footstep_plan import FootstepEvent, footstep_status_message
from robot.command_api.lcm_conversions import vector_message
from robot.command_api.task_status_report import task_status
from robot.control.wholebody.controller_errors import ControllerError, QpFailedError
from robot.control.wholebody.controller_parameters import ControllerParameters
from robot.control.wholebody.robot_state import robot_state_from_message
from robot.control.wholebody.safety_monitor import SafetyMonitor
from robot.control.wholebody.walking_state_machine import WalkingStateMachine
from robot.control.wholebody.whole_body_controller import TickResult, WholeBodyController
from robot.model.robot_description import SIDES, RobotDescription
from robot.model.robot_frames import RobotFrames, mid_feet_z_up

FloatArray = npt.NDArray[np.float64]

# TASK_STATUS goes out every this many ticks (50 Hz at 500 Hz): far above the behaviors' 30 Hz
TASK_STATUS_EVERY_TICKS = 10
# joint damping of the safe mode [N m s/rad]: stiff enough to slow a fall, soft enough to be safe
DAMPING_LEG_SPINE_NM_S_PER_RAD = 30.0
DAMPING_OTHER_NM_S_PER_RAD = 2.0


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
        limits: the command API's limits and defaults.
    """

    def __init__(
        self,
        description: RobotDescription,
        *,
        solver: str = "quadprog",
        parameters: ControllerParameters | None = None,
        clock: Callable[[], float] | None = None,
        limits: CommandLimits = COMMAND_LIMITS,
    ) -> None:
        self.description = description
        options: dict[str, Any] = {"solver": solver, "parameters": parameters}
        if clock is not None:
            options["clock"] = clock
        self.controller = WholeBodyController(description, **options)
        model = self.controller.model
        soles = {side: model.pose(f"{side.lower()}_sole") for side in SIDES}
        mid = mid_feet_z_up(soles["LEFT"], soles["RIGHT"])
        self.intake = CommandIntake(
            description,
            mid.actInv(model.pose("pelvis")),
            self.controller.standing_pelvis_height_m,
            walker=lambda: self.controller.walking,
            reset_walking=self._reset_walking,
            balanced=lambda: self._last_result is not None,
            limits=limits,
        )
        self.commands = self.intake.body_parts
        self.frames = RobotFrames(description)
        if self.frames.model.nframes != model.model.nframes:
            raise ControllerError(
                "the robot frames and the controller's model differ: both must load the "
                "description's MJCF through load_pinocchio_model"
            )
        self.safety = SafetyMonitor(self.controller.standing_pelvis_height_m)
        self.ticks_overrun = 0
        self.ticks = 0
        self._last_result: TickResult | None = None
        self._last_utime: int | None = None
        self._period_s = 0.0
        self._actuator_names = list(description.actuator_joint_names)
        self._poses: dict[str, pin.SE3] = {}
        self._joints = np.array(description.standing_posture, dtype=float)
        self._events: list[FootstepEvent] = []
        self._report_task = False

    @property
    def mode(self) -> int:
        """controller_mode_t WALKING, DAMPING or STOP."""
        return self.intake.mode

    @property
    def mode_reason(self) -> str:
        """Why the controller is in its mode."""
        return self.intake.mode_reason

    @property
    def commands_rejected(self) -> int:
        """Commands refused since the start."""
        return self.intake.commands_rejected

    @property
    def last_rejection(self) -> str:
        """``CHANNEL: reason`` of the latest refusal, or empty."""
        return self.intake.last_rejection

    # ------------------------------------------------------------------------------ commands

    def command(self, channel: str, message: Any) -> CommandOutcome:
        """Takes a decoded command; a refusal changes nothing and says why."""
        return self.intake.command(channel, message)

    def _reset_walking(self) -> None:
        self.controller.walking = WalkingStateMachine(self.controller.omega_per_s)

    # ---------------------------------------------------------------------------------- tick

    def tick(self, state_message: Any) -> ControllerOutput:
        """The messages answering one decoded ROBOT_STATE: ``answer``, then ``report``.

        Raises:
            ControllerError: the state message is unusable (it is dropped; nothing changes).
        """
        command = self.answer(state_message)
        return ControllerOutput(command, *self.report())

    def answer(self, state_message: Any) -> joint_command_t:
        """The JOINT_COMMAND of one decoded ROBOT_STATE: the tick, with nothing else built.

        The drives wait for this message, so a process sends it before it asks for ``report``.

        Raises:
            ControllerError: the state message is unusable (it is dropped; nothing changes).
        """
        state = robot_state_from_message(state_message, self.description)
        if self._last_utime is not None:
            self._period_s = (state.utime - self._last_utime) * 1e-6
        self._last_utime = state.utime
        pelvis = pin.XYZQUATToSE3(state.q[:7])
        self._joints = state.q[7:]
        # the controller's own kinematics of this state gives the robot frames too
        self.controller.observe(state)
        self._poses = self.frames.poses_from(self.controller.model.data)
        self.intake.observe(state.time_s, self._joints, self._poses)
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
        self.intake.footstep_events(events)
        self._events = events
        self._report_task = self.ticks % TASK_STATUS_EVERY_TICKS == 0 or bool(events)
        self.ticks += 1
        return self._joint_command(state.utime, state.v[6:])

    def report(self) -> tuple[controller_status_t, task_status_t | None, list[footstep_status_t]]:
        """CONTROLLER_STATUS, TASK_STATUS (or None) and FOOTSTEP_STATUS of the latest answer."""
        utime = self._last_utime or 0
        return (
            self._status(utime),
            task_status(self.intake, utime) if self._report_task else None,
            [footstep_status_message(event) for event in self._events],
        )

    def _damp(self, reason: str) -> None:
        self.intake.enter(controller_mode_t.DAMPING, reason)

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


__all__ = ["COMMAND_CHANNELS", "CommandOutcome", "ControllerOutput", "ControllerSession"]
