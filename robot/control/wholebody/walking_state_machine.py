"""The footstep queue and the standing / transfer / swing states of walking, with the ICP plan."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import controller_status_t, footstep_status_t
from robot.command_api.footstep_plan import Footstep, FootstepEvent
from robot.control.wholebody.capture_point_planner import (
    CapturePointPlan,
    CapturePointReference,
    CmpSegment,
)
from robot.control.wholebody.swing_trajectory import SwingSample, SwingTrajectory
from robot.model.robot_description import SIDES

FloatArray = npt.NDArray[np.float64]

STANDING = controller_status_t.STANDING
TRANSFER = controller_status_t.TRANSFER
SWING = controller_status_t.SWING
# the plan looks this many steps ahead; past them it plans to stop
PLAN_LOOKAHEAD_STEPS = 6
# the ICP comes to rest over the final stance in this time after the last transfer [s]
PLAN_REST_DURATION_S = 1.0
# a touchdown moved this much further than the ICP plan knows makes it plan again [m]
PLAN_SHIFT_M = 0.01


class WalkingTargets(NamedTuple):
    """What walking asks of the controller this tick.

    Attributes:
        phase: STANDING, TRANSFER or SWING.
        support_sides: the feet in contact, in SIDES order.
        swing_side: the swinging foot, or None.
        swing: the desired swing sole, or None.
        capture_point: the ICP reference.
        next_footstep: the footstep in progress (swinging) or next, or None.
    """

    phase: int
    support_sides: tuple[str, ...]
    swing_side: str | None
    swing: SwingSample | None
    capture_point: CapturePointReference
    next_footstep: Footstep | None


class _Swing:
    def __init__(self, footstep: Footstep, trajectory: SwingTrajectory, start_s: float) -> None:
        self.footstep = footstep
        self.trajectory = trajectory
        self.start_s = start_s
        self.phase = 0.0
        self.rate_per_s = 1.0 / footstep.swing_duration_s
        # where the foot lands: the footstep's sole, moved by the step adjustment
        self.offset_xy = np.zeros(2)
        self.planned_offset_xy = np.zeros(2)

    def landing(self) -> pin.SE3:
        pose = pin.SE3(self.footstep.sole_pose)
        pose.translation = pose.translation + np.array([*self.offset_xy, 0.0])
        return pose


def sole_center_xy(pose: pin.SE3) -> FloatArray:
    """The point of a sole a CMP is planned at: the sole frame's origin, on the ground [m]."""
    return np.asarray(pose.translation[:2], dtype=float)


class WalkingStateMachine:
    """Walks the queued footsteps: transfer, swing, touchdown, until the queue is empty.

    A swing ends at touchdown: its foot switch closing past half the swing, or the swing's
    time being up. When the ICP error exceeds ``speed_up_error_m`` mid-swing, the swing's phase
    rate rises so the foot lands sooner (never faster than ``min_swing_duration_s`` for a whole
    swing); the ICP plan is read at the swing's phase, so it keeps pace.

    Step adjustment: an ICP error vector past ``step_adjust_deadband_m`` moves the swinging
    foot's touchdown by the part of the error beyond the deadband, so the next CMP lands under
    the drifting capture point (a steady push, such as a door against an arm, keeps the single
    support foot's CMP saturated and nothing else can catch it). The shift is at most
    ``step_adjust_max_m``, never more than ``step_adjust_inward_m`` toward the support foot
    (no crossed feet), changes at most ``step_adjust_rate_m_per_s``, and freezes after
    ``step_adjust_until_phase`` of the swing so the touchdown settles; the ICP plan follows it.

    Args:
        omega_per_s: the pendulum frequency of the ICP plan [1/s].
        speed_up_error_m: ICP error above which a swing is sped up [m].
        min_swing_duration_s: the fastest a sped-up swing may go [s].
        first_transfer_min_s: the shortest transfer starting from standing [s].
        step_adjust_deadband_m: ICP error the touchdown ignores [m].
        step_adjust_max_m: largest touchdown shift [m].
        step_adjust_inward_m: largest shift toward the support foot [m].
        step_adjust_rate_m_per_s: fastest change of the shift [m/s].
        step_adjust_until_phase: swing phase after which the shift is held [-].
    """

    def __init__(
        self,
        omega_per_s: float,
        *,
        speed_up_error_m: float = 0.04,
        min_swing_duration_s: float = 0.3,
        first_transfer_min_s: float = 0.4,
        step_adjust_deadband_m: float = 0.03,
        step_adjust_max_m: float = 0.08,
        step_adjust_inward_m: float = 0.01,
        step_adjust_rate_m_per_s: float = 0.5,
        step_adjust_until_phase: float = 0.7,
    ) -> None:
        self.omega_per_s = omega_per_s
        self.step_adjust_deadband_m = step_adjust_deadband_m
        self.step_adjust_max_m = step_adjust_max_m
        self.step_adjust_inward_m = step_adjust_inward_m
        self.step_adjust_rate_m_per_s = step_adjust_rate_m_per_s
        self.step_adjust_until_phase = step_adjust_until_phase
        self.speed_up_error_m = speed_up_error_m
        self.min_swing_duration_s = min_swing_duration_s
        self.first_transfer_min_s = first_transfer_min_s
        self.phase = STANDING
        self.queue: list[Footstep] = []
        self.events: list[FootstepEvent] = []
        self._swing: _Swing | None = None
        self._phase_start_s = 0.0
        self._phase_end_s = 0.0
        self._transfer_from_xy: FloatArray | None = None
        self._plan: CapturePointPlan | None = None
        self._plan_dirty = False
        self._final_transfer_s = 0.25

    @property
    def walking(self) -> bool:
        """Footsteps are queued or in progress."""
        return self.phase != STANDING or bool(self.queue)

    @property
    def swing_footstep(self) -> Footstep | None:
        """The footstep swinging now, or None."""
        return None if self._swing is None else self._swing.footstep

    def enqueue(self, footsteps: Sequence[Footstep], override: bool) -> None:
        """Adds footsteps after the queued ones, or replaces those not started (override)."""
        if override:
            self.queue = list(footsteps)
        else:
            self.queue.extend(footsteps)
        self._plan_dirty = True

    def stop(self) -> None:
        """Drops every footstep not yet started; a swing in progress lands."""
        self.queue = []
        self._plan_dirty = True

    def take_events(self) -> list[FootstepEvent]:
        """The footstep events since the last call, in order."""
        events, self.events = self.events, []
        return events

    def update(
        self,
        now_s: float,
        dt_s: float,
        soles: Mapping[str, pin.SE3],
        contacts: Mapping[str, bool],
        icp_error_m: float,
        icp_error_xy: FloatArray | None = None,
    ) -> WalkingTargets:
        """Advances the phases to ``now_s`` and returns this tick's targets.

        Args:
            now_s: robot time [s].
            dt_s: time since the previous tick [s].
            soles: the measured sole poses, in world.
            contacts: the foot switches.
            icp_error_m: distance of the measured ICP from the reference last tick [m].
            icp_error_xy: that error as a vector, measured minus reference, in world; None
                turns the step adjustment off [m].
        """
        if self.phase == STANDING:
            if self.queue:
                self._start_transfer(now_s, soles, first=True)
        elif self.phase == TRANSFER and now_s >= self._phase_end_s:
            if self.queue:
                self._start_swing(now_s, soles)
            else:
                self.phase = STANDING
                self._plan = None
        elif self.phase == SWING:
            self._advance_swing(now_s, dt_s, soles, contacts, icp_error_m, icp_error_xy)
        if self._plan_dirty and self.phase != STANDING:
            self._replan(soles)
        return self._targets(now_s, soles)

    # ------------------------------------------------------------------------------- phases

    def _start_transfer(self, now_s: float, soles: Mapping[str, pin.SE3], first: bool) -> None:
        self.phase = TRANSFER
        self._phase_start_s = now_s
        if self.queue:
            duration_s = self.queue[0].transfer_duration_s
            if first:
                duration_s = max(duration_s, self.first_transfer_min_s)
        else:
            duration_s = self._final_transfer_s
        self._phase_end_s = now_s + duration_s
        if first:
            self._transfer_from_xy = 0.5 * (
                sole_center_xy(soles["LEFT"]) + sole_center_xy(soles["RIGHT"])
            )
        self._replan(soles)

    def _start_swing(self, now_s: float, soles: Mapping[str, pin.SE3]) -> None:
        footstep = self.queue.pop(0)
        start = pin.SE3(soles[footstep.side])
        trajectory = SwingTrajectory(start, footstep.sole_pose, footstep.swing_height_m)
        self._swing = _Swing(footstep, trajectory, now_s)
        self.phase = SWING
        self._phase_start_s = now_s
        self._phase_end_s = now_s + footstep.swing_duration_s
        self._final_transfer_s = footstep.final_transfer_duration_s
        self.events.append(FootstepEvent(footstep_status_t.STARTED, footstep, now_s, start))
        self._replan(soles)

    def _advance_swing(
        self,
        now_s: float,
        dt_s: float,
        soles: Mapping[str, pin.SE3],
        contacts: Mapping[str, bool],
        icp_error_m: float,
        icp_error_xy: FloatArray | None,
    ) -> None:
        swing = self._swing
        assert swing is not None
        if icp_error_xy is not None and swing.phase < self.step_adjust_until_phase:
            self._adjust_step(swing, icp_error_xy, soles, dt_s)
        if icp_error_m > self.speed_up_error_m:
            fastest = 1.0 / self.min_swing_duration_s
            swing.rate_per_s = min(fastest, swing.rate_per_s * (1.0 + 2.0 * dt_s))
        swing.phase = min(1.0, swing.phase + dt_s * swing.rate_per_s)
        side = swing.footstep.side
        landed = (contacts.get(side, False) and swing.phase > 0.5) or swing.phase >= 1.0
        if not landed:
            return
        footstep = swing.footstep
        self.events.append(
            FootstepEvent(footstep_status_t.COMPLETED, footstep, now_s, pin.SE3(soles[side]))
        )
        # the CMP was on the support foot during the swing; the next transfer leaves from there
        support = SIDES[1 - SIDES.index(side)]
        self._transfer_from_xy = sole_center_xy(soles[support])
        self._swing = None
        self._final_transfer_s = footstep.final_transfer_duration_s
        self._start_transfer(now_s, {**soles, side: swing.landing()}, first=False)

    def _adjust_step(
        self, swing: _Swing, error_xy: FloatArray, soles: Mapping[str, pin.SE3], dt_s: float
    ) -> None:
        error_m = math.hypot(float(error_xy[0]), float(error_xy[1]))
        wanted = np.zeros(2)
        if error_m > self.step_adjust_deadband_m:
            beyond_m = min(error_m - self.step_adjust_deadband_m, self.step_adjust_max_m)
            wanted = np.asarray(error_xy, dtype=float) * (beyond_m / error_m)
        # no more than step_adjust_inward_m toward the support foot, along its lateral axis
        side = swing.footstep.side
        support = soles[SIDES[1 - SIDES.index(side)]]
        outward = support.rotation[:2, 1] * (1.0 if side == "LEFT" else -1.0)
        outward = outward / max(float(np.linalg.norm(outward)), 1e-9)
        along = float(wanted @ outward)
        if along < -self.step_adjust_inward_m:
            wanted = wanted + (-self.step_adjust_inward_m - along) * outward
        step = wanted - swing.offset_xy
        step_m = float(np.linalg.norm(step))
        limit_m = self.step_adjust_rate_m_per_s * dt_s
        if step_m > limit_m:
            step = step * (limit_m / step_m)
        swing.offset_xy = swing.offset_xy + step
        swing.trajectory.move_end_xy(swing.landing().translation[:2])
        if float(np.linalg.norm(swing.offset_xy - swing.planned_offset_xy)) > PLAN_SHIFT_M:
            self._plan_dirty = True

    # --------------------------------------------------------------------------------- plan

    def _replan(self, soles: Mapping[str, pin.SE3]) -> None:
        self._plan_dirty = False
        stance = {side: pin.SE3(soles[side]) for side in SIDES}
        segments: list[CmpSegment] = []
        cmp_xy = (
            self._transfer_from_xy
            if self._transfer_from_xy is not None
            else 0.5 * (sole_center_xy(stance["LEFT"]) + sole_center_xy(stance["RIGHT"]))
        )
        steps = list(self.queue[:PLAN_LOOKAHEAD_STEPS])
        final_transfer_s = self._final_transfer_s
        if self._swing is not None:
            footstep = self._swing.footstep
            support = SIDES[1 - SIDES.index(footstep.side)]
            cmp_xy = sole_center_xy(stance[support])
            segments.append(CmpSegment(footstep.swing_duration_s, cmp_xy, cmp_xy))
            stance[footstep.side] = self._swing.landing()
            self._swing.planned_offset_xy = self._swing.offset_xy.copy()
            final_transfer_s = footstep.final_transfer_duration_s
        elif self.phase == TRANSFER and self.queue:
            footstep = self.queue[0]
            support = SIDES[1 - SIDES.index(footstep.side)]
            target = sole_center_xy(stance[support])
            segments.append(CmpSegment(self._phase_end_s - self._phase_start_s, cmp_xy, target))
            cmp_xy = target
            segments.append(CmpSegment(footstep.swing_duration_s, cmp_xy, cmp_xy))
            stance[footstep.side] = footstep.sole_pose
            final_transfer_s = footstep.final_transfer_duration_s
            steps = steps[1:]
        elif self.phase == TRANSFER:
            # the final transfer, already started
            final_transfer_s = self._phase_end_s - self._phase_start_s
        for footstep in steps:
            support = SIDES[1 - SIDES.index(footstep.side)]
            target = sole_center_xy(stance[support])
            segments.append(CmpSegment(footstep.transfer_duration_s, cmp_xy, target))
            segments.append(CmpSegment(footstep.swing_duration_s, target, target))
            cmp_xy = target
            stance[footstep.side] = footstep.sole_pose
            final_transfer_s = footstep.final_transfer_duration_s
        rest = 0.5 * (sole_center_xy(stance["LEFT"]) + sole_center_xy(stance["RIGHT"]))
        segments.append(CmpSegment(max(final_transfer_s, 0.05), cmp_xy, rest))
        segments.append(CmpSegment(PLAN_REST_DURATION_S, rest, rest))
        self._plan = CapturePointPlan(self._phase_start_s, segments, self.omega_per_s)

    def _plan_time_s(self, now_s: float) -> float:
        if self._swing is not None:
            # a sped-up swing moves the plan along with its phase
            return self._phase_start_s + self._swing.phase * self._swing.footstep.swing_duration_s
        return now_s

    def _targets(self, now_s: float, soles: Mapping[str, pin.SE3]) -> WalkingTargets:
        if self._plan is None:
            rest = 0.5 * (sole_center_xy(soles["LEFT"]) + sole_center_xy(soles["RIGHT"]))
            reference = CapturePointReference(rest, np.zeros(2), rest.copy())
        else:
            reference = self._plan.reference(self._plan_time_s(now_s))
        swing = self._swing
        if swing is None:
            return WalkingTargets(
                self.phase,
                SIDES,
                None,
                None,
                reference,
                self.queue[0] if self.queue else None,
            )
        side = swing.footstep.side
        return WalkingTargets(
            self.phase,
            tuple(s for s in SIDES if s != side),
            side,
            swing.trajectory.sample(swing.phase, swing.rate_per_s),
            reference,
            swing.footstep,
        )
