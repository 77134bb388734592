"""Walking on the kinematic robot: each footstep's transfer, then its sole swung along an arc."""

from __future__ import annotations

from collections.abc import Sequence

import pinocchio as pin

from lcmtypes import controller_status_t, footstep_status_t
from robot.command_api.footstep_plan import Footstep, FootstepEvent
from robot.command_api.trajectories import PoseTrajectory

STANDING = controller_status_t.STANDING
TRANSFER = controller_status_t.TRANSFER
SWING = controller_status_t.SWING


class KinematicWalking:
    """The footstep queue of the kinematic robot, walked exactly on time.

    From standing, a footstep's transfer starts at the first ``advance`` after it is queued;
    its swing follows, then the next footstep's transfer, and after the last one its final
    transfer, then standing. A swing is a minimum-jerk arc to the footstep's sole pose.
    """

    def __init__(self) -> None:
        self.phase = STANDING
        self.queue: list[Footstep] = []
        self._phase_end_s = 0.0
        self._final_transfer = False
        self._start_pending = False
        self._swing: tuple[Footstep, PoseTrajectory] | None = None
        self._events: list[FootstepEvent] = []

    @property
    def walking(self) -> bool:
        """Footsteps are queued or in progress."""
        return self.phase != STANDING or bool(self.queue)

    @property
    def swing_footstep(self) -> Footstep | None:
        """The footstep swinging now, or None."""
        return None if self._swing is None else self._swing[0]

    def enqueue(self, footsteps: Sequence[Footstep], override: bool) -> None:
        """Adds footsteps after the queued ones, or replaces those not started (override)."""
        self.queue = list(footsteps) if override else [*self.queue, *footsteps]
        if footsteps and (self.phase == STANDING or self._final_transfer):
            self._start_pending = True

    def stop(self) -> None:
        """Drops every footstep not yet started; a swing in progress lands."""
        self.queue = []
        self._start_pending = False

    def take_events(self) -> list[FootstepEvent]:
        """The footstep STARTED / COMPLETED events since the last call, in order."""
        events, self._events = self._events, []
        return events

    def advance(self, now_s: float, soles: dict[str, pin.SE3]) -> list[FootstepEvent]:
        """Moves the phases to ``now_s``, writing the swinging sole into ``soles``.

        Returns:
            The events of this call (``take_events`` keeps them too).
        """
        before = len(self._events)
        self._advance(now_s, soles)
        return self._events[before:]

    def _advance(self, now_s: float, soles: dict[str, pin.SE3]) -> None:
        if self._start_pending:
            self._start_pending = False
            if self.queue:
                self.phase, self._final_transfer = TRANSFER, False
                self._phase_end_s = now_s + self.queue[0].transfer_duration_s
        while self.phase != STANDING:
            if self.phase == TRANSFER:
                if now_s < self._phase_end_s:
                    return
                if self._final_transfer or not self.queue:
                    self.phase, self._final_transfer = STANDING, False
                    return
                step = self.queue.pop(0)
                swing = PoseTrajectory(
                    self._phase_end_s,
                    pin.SE3(soles[step.side]),
                    (step.swing_duration_s,),
                    (step.sole_pose,),
                    (step.swing_height_m,),
                )
                self._swing = (step, swing)
                self.phase = SWING
                self._events.append(
                    FootstepEvent(
                        footstep_status_t.STARTED, step, self._phase_end_s, soles[step.side]
                    )
                )
                self._phase_end_s = swing.end_time_s
                continue
            assert self._swing is not None
            step, swing = self._swing
            if now_s < self._phase_end_s:
                soles[step.side] = swing.sample(now_s)
                return
            soles[step.side] = pin.SE3(step.sole_pose)
            self._swing = None
            self._events.append(
                FootstepEvent(
                    footstep_status_t.COMPLETED, step, self._phase_end_s, pin.SE3(step.sole_pose)
                )
            )
            self.phase = TRANSFER
            if self.queue:
                self._phase_end_s += self.queue[0].transfer_duration_s
            else:
                self._final_transfer = True
                self._phase_end_s += step.final_transfer_duration_s
