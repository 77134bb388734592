"""The one intake of the command API: every CONTROLLER_* message, accepted or refused with why.

Both robots (the whole-body controller and the kinematic robot) feed their commands here and
report their task status from here; what differs between them is only how they move.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import channels, controller_mode_t, footstep_list_t, footstep_status_t
from robot.command_api.body_part_intake import BodyPartIntake
from robot.command_api.command_errors import CommandRejectedError, OutOfReachError
from robot.command_api.command_limits import COMMAND_LIMITS, CommandLimits
from robot.command_api.footstep_plan import FootstepEvent, Walker, plan_footsteps
from robot.model.robot_description import SIDES, RobotDescription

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
MODE_NAMES = {
    controller_mode_t.WALKING: "WALKING",
    controller_mode_t.DAMPING: "DAMPING",
    controller_mode_t.STOP: "STOP",
}


class CommandOutcome(NamedTuple):
    """Whether a command was taken, and why not.

    Attributes:
        accepted: it changes what the robot does.
        reason: empty when accepted; otherwise what was wrong.
    """

    accepted: bool
    reason: str = ""


class Refusal(NamedTuple):
    """A well-formed command refused as out of reach, shown on its task until the next one.

    Attributes:
        command_id: the refused command's id.
        target_in_world: what it asked for.
    """

    command_id: int
    target_in_world: pin.SE3


class FootstepProgress(NamedTuple):
    """The latest footstep command and how far it got.

    Attributes:
        command_id: its command_id (0 before any).
        total: its footsteps, with those of QUEUE lists of the same id.
        completed: those landed.
    """

    command_id: int = 0
    total: int = 0
    completed: int = 0


class CommandIntake:
    """Takes every command of the API, keeps what was accepted, and counts what was refused.

    A command changes nothing when refused. Leaving WALKING (a DAMPING or STOP request, or the
    robot's own safety) stops every trajectory where it is and drops the footsteps; WALKING
    comes back only when the robot stands upright.

    Args:
        description: the robot description.
        standing_pelvis_in_mid_feet: the pelvis pose over the mid-feet frame when standing.
        standing_pelvis_height_m: the pelvis height above the soles when standing [m].
        walker: the robot's walking now (a robot may replace it on a reset).
        reset_walking: drops every footstep and starts walking over from standing.
        balanced: whether the robot balances at all yet (WALKING needs it too).
        limits: what is accepted, and the defaults.
        mode_reason: why the robot is in WALKING at the start.
    """

    def __init__(
        self,
        description: RobotDescription,
        standing_pelvis_in_mid_feet: pin.SE3,
        standing_pelvis_height_m: float,
        *,
        walker: Callable[[], Walker],
        reset_walking: Callable[[], None],
        balanced: Callable[[], bool] = lambda: True,
        limits: CommandLimits = COMMAND_LIMITS,
        mode_reason: str = "balancing",
    ) -> None:
        self.description = description
        self.limits = limits
        self.body_parts = BodyPartIntake(description, standing_pelvis_in_mid_feet, limits)
        self.standing_pelvis_height_m = standing_pelvis_height_m
        self.walker = walker
        self._reset_walking = reset_walking
        self._balanced = balanced
        self.mode = controller_mode_t.WALKING
        self.mode_reason = mode_reason
        self.commands_rejected = 0
        self.last_rejection = ""
        self.footstep_progress = FootstepProgress()
        self.refusals: dict[str, Refusal] = {}
        self.now_s = 0.0
        self.joints = np.array(description.standing_posture, dtype=float)
        self.poses: dict[str, pin.SE3] = {}

    def observe(self, now_s: float, joints: FloatArray, poses: Mapping[str, pin.SE3]) -> None:
        """The robot now: robot time [s], joint positions, ``ROBOT_FRAME_NAMES`` poses."""
        self.now_s = now_s
        self.joints = np.asarray(joints, dtype=float)
        self.poses = dict(poses)
        self.body_parts.observe(now_s, self.joints, self.poses)

    # ------------------------------------------------------------------------------ commands

    def command(self, channel: str, message: Any) -> CommandOutcome:
        """Takes a decoded command from its channel; a refusal changes nothing and says why."""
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
                    f"the controller is in {mode_name(self.mode)} ({self.mode_reason}); "
                    "request WALKING first"
                )
            elif not self.poses:
                raise CommandRejectedError("no robot state yet; commands start with the first")
            elif channel == channels.CONTROLLER_FOOTSTEPS:
                self._footsteps(message)
            else:
                self.body_parts.handle(BODY_PART_CHANNELS[channel], message, self.walker().walking)
        except CommandRejectedError as error:
            self.commands_rejected += 1
            self.last_rejection = f"{channel}: {error}"
            if isinstance(error, OutOfReachError):
                command_id = int(getattr(message, "command_id", 0))
                self.refusals[error.task] = Refusal(command_id, error.target_in_world)
            return CommandOutcome(False, str(error))
        for task in _tasks_of(channel, message):
            self.refusals.pop(task, None)
        return CommandOutcome(True)

    def _mode_request(self, message: controller_mode_t) -> None:
        if message.mode not in MODE_NAMES:
            raise CommandRejectedError(
                f"unknown controller mode {message.mode}; known: WALKING, DAMPING, STOP"
            )
        reason = f"requested: {message.reason}" if message.reason else "requested"
        if message.mode != controller_mode_t.WALKING:
            self.enter(message.mode, reason)
            return
        if self.mode != controller_mode_t.WALKING:
            if not self._balanced() or not self.upright():
                raise CommandRejectedError("WALKING needs the robot standing upright on both feet")
            self.reset_motion()
        self.mode, self.mode_reason = message.mode, reason

    def upright(self) -> bool:
        """The pelvis stands high enough above the lower sole to walk again."""
        pelvis = self.poses.get("Pelvis")
        if pelvis is None:
            return False
        lower_sole_m = min(self.poses[f"{s.title()}Sole"].translation[2] for s in SIDES)
        height_m = pelvis.translation[2] - lower_sole_m
        return bool(height_m > self.limits.upright_fraction * self.standing_pelvis_height_m)

    def _footsteps(self, message: footstep_list_t) -> None:
        if self.body_parts.lifted is not None:
            raise CommandRejectedError("footsteps are refused while a foot trajectory is active")
        soles = {side: self.poses[f"{side.title()}Sole"] for side in SIDES}
        walker = self.walker()
        override, planned = plan_footsteps(message, soles, walker, self.limits)
        walker.enqueue(planned, override)
        progress = self.footstep_progress
        if override or progress.command_id != message.command_id:
            progress = FootstepProgress(int(message.command_id))
        self.footstep_progress = progress._replace(total=progress.total + len(planned))

    def footstep_events(self, events: Iterable[FootstepEvent]) -> None:
        """Counts the landings of the latest footstep command."""
        for event in events:
            progress = self.footstep_progress
            if (
                event.status == footstep_status_t.COMPLETED
                and progress.command_id == event.footstep.command_id
            ):
                self.footstep_progress = progress._replace(completed=progress.completed + 1)

    # --------------------------------------------------------------------------------- modes

    def reset_motion(self) -> None:
        """Every trajectory stops where it is and walking starts over from standing."""
        self.body_parts.clear()
        self._reset_walking()

    def enter(self, mode: int, reason: str) -> None:
        """Leaves (or re-enters) a mode for a reason, stopping every motion."""
        self.reset_motion()
        self.mode, self.mode_reason = mode, reason


def _tasks_of(channel: str, message: Any) -> tuple[str, ...]:
    # the tasks (TASK_NAMES) an accepted command takes over
    side = "left" if getattr(message, "side", 0) == 0 else "right"
    return {
        channels.CONTROLLER_NECK_TRAJECTORY: ("neck",),
        channels.CONTROLLER_ARM_TRAJECTORY: (f"{side}_arm",),
        channels.CONTROLLER_HAND_POSE_TRAJECTORY: (f"{side}_arm",),
        channels.CONTROLLER_CHEST_TRAJECTORY: ("spine",),
        channels.CONTROLLER_PELVIS_TRAJECTORY: ("pelvis",),
        channels.CONTROLLER_FOOT_TRAJECTORY: (f"{side}_foot",),
        channels.CONTROLLER_HAND_COMMAND: ("left_hand",),
        channels.CONTROLLER_GRIPPER_COMMAND: ("right_gripper",),
        channels.CONTROLLER_WHOLE_BODY_TRAJECTORY: ("whole_body", "pelvis", "spine"),
        channels.CONTROLLER_FOOTSTEPS: ("footsteps",),
    }.get(channel, ())


def mode_name(mode: int) -> str:
    """WALKING, DAMPING or STOP, else the number."""
    return MODE_NAMES.get(mode, str(mode))
