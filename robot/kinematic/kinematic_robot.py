"""A robot that takes the controller's commands and moves kinematically: no dynamics, no LCM."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import (
    controller_status_t,
    footstep_status_t,
    robot_state_estimate_t,
    task_status_t,
    task_tracking_t,
    twist3d_t,
)
from robot.command_api.body_part_targets import BodyPartTargets
from robot.command_api.command_intake import CommandIntake, CommandOutcome
from robot.command_api.command_limits import COMMAND_LIMITS, CommandLimits
from robot.command_api.footstep_plan import footstep_status_message
from robot.command_api.lcm_conversions import pose_message, vector_message
from robot.command_api.task_names import TASK_NAMES
from robot.command_api.task_status_report import task_status, task_tracking
from robot.kinematic.frame_ik import ORIENTATION, POSE, POSITION, solve_frame_ik
from robot.kinematic.kinematic_walking import KinematicWalking
from robot.model.robot_description import SIDES, RobotDescription
from robot.model.robot_frames import RobotFrames, mid_feet_z_up

FloatArray = npt.NDArray[np.float64]

QP_SOLVER_NAME = "kinematic"
SOLE_FRAMES = {"LEFT": "left_sole", "RIGHT": "right_sole"}
PALM_FRAMES = {"LEFT": "left_palm", "RIGHT": "right_palm"}
# the leg IK runs every step from the last solution, so a few iterations keep it converged
LEG_IK_ITERATIONS = 30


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


class KinematicRobot:
    """The controller's command API on a robot that moves exactly as commanded.

    Commands go through the same ``CommandIntake`` as the whole-body controller's, so they are
    accepted or refused alike, with the same reasons and task status; only the motion differs.
    The robot starts standing at the standing posture with the mid-feet frame at the world
    origin, facing +x. Every ``step`` samples the accepted commands' targets: joint targets are
    taken as they are; palm poses and chest orientations are solved by inverse kinematics from
    the last posture (an unreachable one ends at the closest pose, and its task shows the error
    left); the pelvis keeps its commanded offset over the mid-feet frame of the current soles,
    and the legs are solved to keep the soles where walking and foot trajectories put them.

    Args:
        description: the robot description.
        now_s: robot time at the start [s].
        limits: the command API's limits and defaults.
    """

    def __init__(
        self,
        description: RobotDescription,
        now_s: float = 0.0,
        limits: CommandLimits = COMMAND_LIMITS,
    ) -> None:
        self.description = description
        self.frames = RobotFrames(description)
        self.rejections: list[CommandRejection] = []
        self.walking = KinematicWalking()
        self._now_s = _utime(now_s) * 1e-6
        self._period_s = 0.0
        self._joints = np.array(description.standing_posture, dtype=float)
        self._velocities = np.zeros_like(self._joints)
        upright = pin.SE3(np.eye(3), np.array([0.0, 0.0, description.standing_pelvis_height_m]))
        standing = self.frames.poses_in_world(upright, self._joints)
        # the pelvis over the mid-feet frame at the standing posture, which walking keeps
        self._standing_pelvis = standing["MidFeetZUp"].actInv(upright)
        self._pelvis = pin.SE3(self._standing_pelvis)
        self._pelvis_twist = np.zeros(6)
        self._soles = {
            side: self._pelvis * upright.actInv(standing[f"{side.title()}Sole"]) for side in SIDES
        }
        self.intake = CommandIntake(
            description,
            self._standing_pelvis,
            float(self._standing_pelvis.translation[2]),
            walker=lambda: self.walking,
            reset_walking=self.walking.stop,
            limits=limits,
            mode_reason="kinematic robot",
        )
        self._lifted_side: str | None = None
        self._arm_indices = {
            side: list(description.joint_indices(f"{side.lower()}_arm")) for side in SIDES
        }
        self._leg_indices = {
            side: list(description.joint_indices(f"{side.lower()}_leg")) for side in SIDES
        }
        self._body_indices = [
            i for i in range(len(self._joints)) if i not in {*sum(self._leg_indices.values(), [])}
        ]
        self._solve_legs()
        self._poses = self.frames.poses_in_world(self._pelvis, self._joints)
        self.intake.observe(self._now_s, self._joints, self._poses)

    # ----------------------------------------------------------------------------- commands

    @property
    def now_s(self) -> float:
        """Robot time of the last step [s]."""
        return self._now_s

    @property
    def mode(self) -> int:
        """controller_mode_t WALKING, DAMPING or STOP, as requested."""
        return self.intake.mode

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
            Whether it was accepted; a refused command changes nothing and is appended to
            ``rejections``.
        """
        outcome = self.intake.command(channel, message)
        if not outcome.accepted:
            command_id = int(getattr(message, "command_id", 0))
            self.rejections.append(
                CommandRejection(self._now_s, channel, command_id, outcome.reason)
            )
        return outcome

    # --------------------------------------------------------------------------------- stepping

    def step(self, now_s: float) -> None:
        """Advances every trajectory, the walking and the legs to a robot time.

        Args:
            now_s: robot time [s]; a time before the last step holds the state.
        """
        # on the whole microseconds of the state's utime, as the controller sees time
        now_s = _utime(max(now_s, self._now_s)) * 1e-6
        period_s = now_s - self._now_s
        previous_joints, previous_pelvis = self._joints.copy(), pin.SE3(self._pelvis)
        self._now_s, self._period_s = now_s, period_s
        self.intake.footstep_events(self.walking.advance(now_s, self._soles))
        targets = self.intake.body_parts.targets(now_s)
        self._move_foot(targets)
        offset = targets.pelvis_offset
        standing = self._standing_pelvis
        self._pelvis = mid_feet_z_up(self._soles["LEFT"], self._soles["RIGHT"]) * pin.SE3(
            offset.rotation, standing.translation + offset.translation
        )
        self._joints[self._body_indices] = targets.joint_positions[self._body_indices]
        self._solve_chest(targets)
        self._solve_palms(targets)
        self._solve_legs()
        self._poses = self.frames.poses_in_world(self._pelvis, self._joints)
        if period_s > 0.0:
            self._velocities = (self._joints - previous_joints) / period_s
            self._pelvis_twist = pin.log6(previous_pelvis.actInv(self._pelvis)).vector / period_s
        self.intake.observe(now_s, self._joints, self._poses)

    def _move_foot(self, targets: BodyPartTargets) -> None:
        self._lifted_side = None
        if targets.lifted_foot is not None and targets.lifted_foot_target is not None:
            self._lifted_side = targets.lifted_foot
            self._soles[targets.lifted_foot] = pin.SE3(targets.lifted_foot_target.pose)

    def _solve_chest(self, targets: BodyPartTargets) -> None:
        if targets.spine_in_joint_space or targets.chest_orientation is None:
            return
        goal = pin.SE3(targets.chest_orientation, np.zeros(3))
        indices = self.description.joint_indices("spine")
        result = solve_frame_ik(
            self.frames, self._pelvis, self._joints, "chest", indices, goal, task=ORIENTATION
        )
        self._joints = result.joint_positions

    def _solve_palms(self, targets: BodyPartTargets) -> None:
        for side, target in targets.palms.items():
            weights = targets.palm_axis_weights.get(side)
            # orientation weights all zero leave it free; per-axis weights are not modelled
            free = weights is not None and not np.any(weights.orientation)
            result = solve_frame_ik(
                self.frames,
                self._pelvis,
                self._joints,
                PALM_FRAMES[side],
                self._arm_indices[side],
                target.pose,
                control_frame=targets.palm_control_frames.get(side),
                task=POSITION if free else POSE,
            )
            self._joints = result.joint_positions

    def _solve_legs(self) -> None:
        for side in SIDES:
            result = solve_frame_ik(
                self.frames,
                self._pelvis,
                self._joints,
                SOLE_FRAMES[side],
                self._leg_indices[side],
                self._soles[side],
                max_iterations=LEG_IK_ITERATIONS,
            )
            self._joints = result.joint_positions

    # ---------------------------------------------------------------------------------- outputs

    def take_footstep_events(self) -> list[footstep_status_t]:
        """The footstep STARTED / COMPLETED events since the last call, in order."""
        return [footstep_status_message(event) for event in self.walking.take_events()]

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
        swing = self.walking.swing_footstep
        lifted = {None if swing is None else swing.side, self._lifted_side}
        message.left_foot_in_contact = "LEFT" not in lifted
        message.right_foot_in_contact = "RIGHT" not in lifted
        return message

    def controller_status_message(self) -> controller_status_t:
        """The controller status, labelled ``qp_solver="kinematic"``."""
        message = controller_status_t()
        message.utime = _utime(self._now_s)
        message.mode = self.intake.mode
        message.mode_reason = self.intake.mode_reason
        message.walking_state = self.walking.phase
        swing = self.walking.swing_footstep
        message.support_side = {
            None: controller_status_t.SUPPORT_BOTH,
            "LEFT": controller_status_t.SUPPORT_RIGHT,
            "RIGHT": controller_status_t.SUPPORT_LEFT,
        }[None if swing is None else swing.side]
        message.footsteps_remaining = len(self.walking.queue) + (swing is not None)
        message.current_footstep_id = 0 if swing is None else swing.footstep_id
        ground = mid_feet_z_up(self._soles["LEFT"], self._soles["RIGHT"]).translation.copy()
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
        message.commands_rejected = self.intake.commands_rejected
        message.last_rejection = self.intake.last_rejection
        return message

    def task_status_message(self) -> task_status_t:
        """One task_tracking_t per body-part task, in ``TASK_NAMES`` order."""
        return task_status(self.intake, _utime(self._now_s))

    def task_tracking(self, task_name: str) -> task_tracking_t:
        """The tracking of one task (see ``TASK_NAMES``)."""
        return task_tracking(self.intake, task_name)


def _utime(time_s: float) -> int:
    return int(round(time_s * 1e6))


__all__ = ["QP_SOLVER_NAME", "TASK_NAMES", "CommandRejection", "KinematicRobot"]
