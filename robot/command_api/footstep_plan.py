"""Footstep lists into accepted footsteps, the same for every robot, and their status events."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import NamedTuple, Protocol

import pinocchio as pin

from lcmtypes import footstep_list_t, footstep_status_t
from robot.command_api.command_limits import CommandLimits
from robot.command_api.command_parsing import (
    check_footstep_list,
    check_step_reach,
    footstep_request,
)
from robot.command_api.lcm_conversions import pose_message
from robot.model.robot_description import SIDES


@dataclass(frozen=True)
class Footstep:
    """One accepted footstep, its defaults filled in.

    Attributes:
        command_id: of the footstep list it came in.
        index: its position in that list.
        footstep_id: the sender's id of it.
        side: LEFT or RIGHT.
        sole_pose: the sole in world at touchdown.
        swing_duration_s: single-support time [s].
        swing_height_m: apex above the higher end [m].
        transfer_duration_s: double support before it [s].
        final_transfer_duration_s: double support after it when it is the last [s].
    """

    command_id: int
    index: int
    footstep_id: int
    side: str
    sole_pose: pin.SE3
    swing_duration_s: float
    swing_height_m: float
    transfer_duration_s: float
    final_transfer_duration_s: float


class FootstepEvent(NamedTuple):
    """A lift-off (STARTED) or touchdown (COMPLETED) of a footstep.

    Attributes:
        status: footstep_status_t STARTED or COMPLETED.
        footstep: the footstep.
        time_s: robot time of the event [s].
        actual_sole_pose: the sole then, in world.
    """

    status: int
    footstep: Footstep
    time_s: float
    actual_sole_pose: pin.SE3


class Walker(Protocol):
    """What the intake needs of a robot's walking: its queue, its swing, and to take steps."""

    @property
    def walking(self) -> bool:
        """Footsteps are queued or in progress."""
        ...

    @property
    def queue(self) -> Sequence[Footstep]:
        """The footsteps not yet started, in order."""
        ...

    @property
    def swing_footstep(self) -> Footstep | None:
        """The footstep swinging now, or None."""
        ...

    def enqueue(self, footsteps: Sequence[Footstep], override: bool) -> None:
        """Adds footsteps after the queued ones, or replaces those not started (override)."""
        ...


def first_positive(values: Sequence[float], default: float) -> float:
    """The first value above 0, else ``default``: how an unset duration or height is filled."""
    return next((float(v) for v in values if v > 0.0), default)


def plan_footsteps(
    message: footstep_list_t,
    soles: Mapping[str, pin.SE3],
    walker: Walker,
    limits: CommandLimits,
) -> tuple[bool, list[Footstep]]:
    """The footsteps of a list, checked against where the feet will be; True for OVERRIDE.

    A duration or height <= 0 of a footstep takes the list's, and one <= 0 there the default of
    ``limits``; every footstep must be within step reach of the other foot as it will stand.

    Args:
        message: the footstep list.
        soles: the sole poses in world now, by side.
        walker: the robot's walking, for the swing and the footsteps queued.
        limits: the reach and the defaults.

    Raises:
        CommandRejectedError: the list is malformed or a footstep is out of reach.
    """
    override = check_footstep_list(message)
    stance = {side: pin.SE3(soles[side]) for side in SIDES}
    swing = walker.swing_footstep
    if swing is not None:
        stance[swing.side] = swing.sole_pose
    for queued in [] if override else walker.queue:
        stance[queued.side] = queued.sole_pose
    planned = []
    for index, step in enumerate(message.footsteps):
        side, pose, swing_duration_s, swing_height_m = footstep_request(step, index)
        swing_s = first_positive(
            (swing_duration_s, message.swing_duration_s), limits.swing_duration_s
        )
        height_m = first_positive((swing_height_m, message.swing_height_m), limits.swing_height_m)
        check_step_reach(pose, stance[SIDES[1 - SIDES.index(side)]], f"footstep {index}", limits)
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
                first_positive((message.transfer_duration_s,), limits.transfer_duration_s),
                first_positive((message.final_transfer_duration_s,), limits.transfer_duration_s),
            )
        )
    return override, planned


def footstep_status_message(event: FootstepEvent) -> footstep_status_t:
    """The FOOTSTEP_STATUS message of an event."""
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
