"""Walking, tick by tick: phases, footstep events, touchdown, speed-up, stop and override."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import footstep_status_t
from robot.command_api.footstep_plan import Footstep, FootstepEvent
from robot.control.wholebody.walking_state_machine import (
    STANDING,
    SWING,
    TRANSFER,
    WalkingStateMachine,
    WalkingTargets,
)

DT_S = 0.01
SWING_S = 0.5
OMEGA_PER_S = math.sqrt(9.81 / 0.9)


def _sole(x: float, y: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, 0.0]))


def _step(index: int, side: str, x: float, command_id: int = 1) -> Footstep:
    y = 0.09 if side == "LEFT" else -0.09
    return Footstep(
        command_id=command_id,
        index=index,
        footstep_id=100 * command_id + index,
        side=side,
        sole_pose=_sole(x, y),
        swing_duration_s=SWING_S,
        swing_height_m=0.05,
        transfer_duration_s=0.3,
        final_transfer_duration_s=0.4,
    )


ContactRule = Callable[[float, str], bool]


@dataclass
class _Walk:
    """A scripted robot: the soles follow the swing targets; switches are scripted."""

    machine: WalkingStateMachine = field(default_factory=lambda: WalkingStateMachine(OMEGA_PER_S))
    soles: dict[str, pin.SE3] = field(
        default_factory=lambda: {"LEFT": _sole(0.0, 0.09), "RIGHT": _sole(0.0, -0.09)}
    )
    now_s: float = 0.0
    phases: list[tuple[float, int]] = field(default_factory=list)
    events: list[FootstepEvent] = field(default_factory=list)
    targets: list[WalkingTargets] = field(default_factory=list)
    swing_started_s: float | None = None

    def tick(
        self,
        icp_error_m: float = 0.0,
        swing_contact: ContactRule | None = None,
        icp_error_xy: tuple[float, float] | None = None,
    ) -> None:
        self.now_s += DT_S
        swing = self.machine.swing_footstep
        contacts = {"LEFT": True, "RIGHT": True}
        if swing is not None:
            assert self.swing_started_s is not None
            elapsed_s = self.now_s - self.swing_started_s
            contacts[swing.side] = bool(swing_contact and swing_contact(elapsed_s, swing.side))
        error_xy = None if icp_error_xy is None else np.array(icp_error_xy)
        targets = self.machine.update(
            self.now_s, DT_S, self.soles, contacts, icp_error_m, error_xy
        )
        self.targets.append(targets)
        self.phases.append((self.now_s, targets.phase))
        for event in self.machine.take_events():
            self.events.append(event)
            if event.status == footstep_status_t.STARTED:
                self.swing_started_s = event.time_s
            else:
                self.soles[event.footstep.side] = event.footstep.sole_pose
        if targets.swing is not None:
            assert targets.swing_side is not None
            self.soles[targets.swing_side] = targets.swing.pose

    def run(self, duration_s: float, **kwargs: object) -> None:
        for _ in range(round(duration_s / DT_S)):
            self.tick(**kwargs)  # type: ignore[arg-type]

    def run_until_standing(self, limit_s: float = 10.0, **kwargs: object) -> None:
        for _ in range(round(limit_s / DT_S)):
            self.tick(**kwargs)  # type: ignore[arg-type]
            if self.phases[-1][1] == STANDING and not self.machine.walking:
                return
        raise AssertionError("never came back to standing")

    def phase_sequence(self) -> list[int]:
        sequence: list[int] = []
        for _, phase in self.phases:
            if not sequence or sequence[-1] != phase:
                sequence.append(phase)
        return sequence

    def swing_durations_s(self) -> list[float]:
        started = [e.time_s for e in self.events if e.status == footstep_status_t.STARTED]
        completed = [e.time_s for e in self.events if e.status == footstep_status_t.COMPLETED]
        return [end - start for start, end in zip(started, completed)]

    def summary(self) -> list[tuple[int, int]]:
        return [(e.status, e.footstep.footstep_id) for e in self.events]


STARTED, COMPLETED = footstep_status_t.STARTED, footstep_status_t.COMPLETED


def test_two_footsteps_go_through_transfer_and_swing_twice_and_back_to_standing() -> None:
    walk = _Walk()
    walk.run(0.1)
    first, second = _step(0, "LEFT", 0.2), _step(1, "RIGHT", 0.2)
    walk.machine.enqueue([first, second], override=False)
    assert walk.machine.walking
    walk.run_until_standing()
    assert walk.phase_sequence() == [
        STANDING,
        TRANSFER,
        SWING,
        TRANSFER,
        SWING,
        TRANSFER,
        STANDING,
    ]
    assert walk.summary() == [
        (STARTED, first.footstep_id),
        (COMPLETED, first.footstep_id),
        (STARTED, second.footstep_id),
        (COMPLETED, second.footstep_id),
    ]
    assert walk.events[0].footstep is first and walk.events[2].footstep is second
    assert not walk.machine.walking


def test_the_phases_last_their_planned_durations() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2), _step(1, "RIGHT", 0.2)], override=False)
    walk.run_until_standing()
    starts = [walk.phases[0][0]] + [e.time_s for e in walk.events]
    durations = np.diff(starts)
    # the first transfer is stretched to first_transfer_min_s (0.4 s); each swing ends within a
    # tick of its duration; the second transfer is the footstep's 0.3 s
    np.testing.assert_allclose(durations, [0.4, SWING_S, 0.3, SWING_S], atol=DT_S + 1e-9)
    final_transfer_s = walk.phases[-1][0] - walk.events[-1].time_s
    assert final_transfer_s == pytest.approx(0.4, abs=DT_S + 1e-9)


def test_events_carry_the_sole_poses_at_lift_off_and_touchdown() -> None:
    walk = _Walk()
    step = _step(0, "LEFT", 0.2)
    walk.machine.enqueue([step], override=False)
    walk.run_until_standing()
    started, completed = walk.events
    np.testing.assert_allclose(started.actual_sole_pose.translation, [0.0, 0.09, 0.0])
    # the measured sole, here the last tick's target, a tick before the end of a min-jerk swing
    np.testing.assert_allclose(
        completed.actual_sole_pose.translation, step.sole_pose.translation, atol=1e-3
    )
    assert started.time_s < completed.time_s


def test_during_a_swing_only_the_other_foot_supports() -> None:
    walk = _Walk()
    step = _step(0, "RIGHT", 0.15)
    walk.machine.enqueue([step], override=False)
    walk.run_until_standing()
    swinging = [t for t in walk.targets if t.phase == SWING]
    assert swinging
    for targets in swinging:
        assert targets.support_sides == ("LEFT",)
        assert targets.swing_side == "RIGHT"
        assert targets.swing is not None
        assert targets.next_footstep is step
    for targets in walk.targets:
        if targets.phase != SWING:
            assert targets.support_sides == ("LEFT", "RIGHT")
            assert targets.swing is None
    # halfway through, the foot is up
    middle = swinging[len(swinging) // 2].swing
    assert middle is not None and middle.pose.translation[2] > 0.04


def test_standing_again_the_icp_rests_between_the_new_feet() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2), _step(1, "RIGHT", 0.2)], override=False)
    walk.run_until_standing()
    walk.run(0.1)
    reference = walk.targets[-1].capture_point
    np.testing.assert_allclose(reference.icp_xy, [0.2, 0.0], atol=1e-9)
    np.testing.assert_allclose(reference.icp_velocity_xy, 0.0, atol=1e-12)


def test_the_foot_switch_past_half_the_swing_lands_the_foot_early() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
    walk.run_until_standing(swing_contact=lambda elapsed_s, side: elapsed_s >= 0.3)
    (duration_s,) = walk.swing_durations_s()
    assert duration_s == pytest.approx(0.3, abs=1e-9)


def test_a_foot_switch_before_half_the_swing_does_not_land_the_foot() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
    # closed (scuffing) through the first 40 % of the swing, then open
    walk.run_until_standing(swing_contact=lambda elapsed_s, side: elapsed_s < 0.2)
    (duration_s,) = walk.swing_durations_s()
    assert duration_s == pytest.approx(SWING_S, abs=DT_S + 1e-9)


def test_a_switch_closed_from_lift_off_lands_the_foot_just_past_half_the_swing() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
    walk.run_until_standing(swing_contact=lambda elapsed_s, side: True)
    (duration_s,) = walk.swing_durations_s()
    assert 0.5 * SWING_S < duration_s <= 0.5 * SWING_S + DT_S + 1e-9


def test_a_large_icp_error_speeds_the_swing_up() -> None:
    nominal, hurried = _Walk(), _Walk()
    for walk, error_m in ((nominal, 0.0), (hurried, 0.1)):
        walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
        walk.run_until_standing(icp_error_m=error_m)
    (nominal_s,) = nominal.swing_durations_s()
    (hurried_s,) = hurried.swing_durations_s()
    assert hurried_s < nominal_s - 5 * DT_S
    # never faster than min_swing_duration_s (0.3 s)
    assert hurried_s >= 0.3 - 1e-9
    # the foot still lands where the footstep says, at rest
    touchdown = [t.swing for t in hurried.targets if t.swing is not None][-1]
    np.testing.assert_allclose(touchdown.pose.translation, [0.2, 0.09, 0.0], atol=2e-3)


def test_an_icp_error_below_the_threshold_leaves_the_swing_alone() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
    walk.run_until_standing(icp_error_m=0.039)
    (duration_s,) = walk.swing_durations_s()
    assert duration_s == pytest.approx(SWING_S, abs=DT_S + 1e-9)


def _touchdown_xy(walk: _Walk) -> np.ndarray:
    return [t.swing for t in walk.targets if t.swing is not None][-1].pose.translation[:2]


def test_a_drifting_capture_point_moves_the_touchdown_beyond_the_deadband_and_bounded() -> None:
    # deadband 0.03 m, at most 0.08 m: an error of 0.07 m to the left and 0.02 m forward (norm
    # 0.0728 m) moves the left foot 0.0428 m along the error; a huge one by 0.08 m
    for error_xy, expected_shift_m in (((0.02, 0.07), 0.0428), ((0.0, 0.5), 0.08)):
        walk = _Walk()
        walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
        walk.run_until_standing(icp_error_xy=error_xy)
        direction = np.array(error_xy) / np.linalg.norm(error_xy)
        expected = np.array([0.2, 0.09]) + expected_shift_m * direction
        np.testing.assert_allclose(_touchdown_xy(walk), expected, atol=2e-3)
        (completed,) = [e for e in walk.events if e.status == COMPLETED]
        assert completed.footstep.sole_pose.translation[0] == pytest.approx(0.2)  # as commanded


def test_the_touchdown_barely_moves_toward_the_support_foot_or_inside_the_deadband() -> None:
    # the left foot swings; an error to the right (toward the right support foot) moves it at
    # most 0.01 m inward, and an error inside the deadband not at all
    inward, small = _Walk(), _Walk()
    for walk, error_xy in ((inward, (0.0, -0.2)), (small, (0.02, 0.02))):
        walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
        walk.run_until_standing(icp_error_xy=error_xy)
    np.testing.assert_allclose(_touchdown_xy(inward), [0.2, 0.08], atol=2e-3)
    np.testing.assert_allclose(_touchdown_xy(small), [0.2, 0.09], atol=1e-4)


def test_stop_during_a_swing_lands_it_and_drops_the_rest() -> None:
    walk = _Walk()
    first, second = _step(0, "LEFT", 0.2), _step(1, "RIGHT", 0.2)
    walk.machine.enqueue([first, second], override=False)
    while walk.machine.swing_footstep is None:
        walk.tick()
    walk.run(0.1)
    walk.machine.stop()
    walk.run_until_standing()
    assert walk.summary() == [(STARTED, first.footstep_id), (COMPLETED, first.footstep_id)]
    assert walk.phase_sequence()[-2:] == [TRANSFER, STANDING]


def test_stop_during_the_first_transfer_starts_no_footstep() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
    walk.run(0.1)
    walk.machine.stop()
    walk.run_until_standing()
    assert walk.events == []
    assert walk.phase_sequence() == [TRANSFER, STANDING]


def test_override_replaces_the_queued_footsteps_but_not_the_swing() -> None:
    walk = _Walk()
    first, second = _step(0, "LEFT", 0.2), _step(1, "RIGHT", 0.2)
    replacement = _step(0, "RIGHT", 0.1, command_id=2)
    walk.machine.enqueue([first, second], override=False)
    while walk.machine.swing_footstep is None:
        walk.tick()
    walk.machine.enqueue([replacement], override=True)
    walk.run_until_standing()
    assert walk.summary() == [
        (STARTED, first.footstep_id),
        (COMPLETED, first.footstep_id),
        (STARTED, replacement.footstep_id),
        (COMPLETED, replacement.footstep_id),
    ]
    np.testing.assert_allclose(walk.soles["RIGHT"].translation, [0.1, -0.09, 0.0], atol=1e-9)


def test_enqueue_without_override_appends() -> None:
    walk = _Walk()
    first, second = _step(0, "LEFT", 0.2), _step(0, "RIGHT", 0.2, command_id=2)
    walk.machine.enqueue([first], override=False)
    walk.tick()
    walk.machine.enqueue([second], override=False)
    walk.run_until_standing()
    assert [e.footstep.footstep_id for e in walk.events] == [100, 100, 200, 200]


def test_take_events_hands_each_event_over_once() -> None:
    walk = _Walk()
    walk.machine.enqueue([_step(0, "LEFT", 0.2)], override=False)
    walk.run_until_standing()
    assert len(walk.events) == 2
    assert walk.machine.take_events() == []
