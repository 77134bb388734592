"""Robot time from robot states: it follows the newest state, and no replayed or far-future
state moves it."""

from __future__ import annotations

from typing import Any

import lcm

from lcmtypes import channels, robot_state_estimate_t
from lcmtypes.guarded_edge import GuardedEdge
from robot.process.robot_clock import MAX_STEP_S, RobotClock

TICK_US = 4_000


def state(utime: int) -> Any:
    message = robot_state_estimate_t()
    message.utime = utime
    return message


def publish(lc: lcm.LCM, *utimes: int) -> None:
    for utime in utimes:
        lc.publish(channels.ROBOT_STATE, state(utime).encode())
    while lc.handle_timeout(0) > 0:
        pass


def test_robot_time_is_the_newest_state_and_ignores_replays() -> None:
    lc = lcm.LCM("memq://")
    edge = GuardedEdge(lc)
    clock = RobotClock(edge, monotonic=lambda: 100.0)
    assert not clock.from_robot_state

    publish(lc, 1_000_000, 1_004_000, 1_000_000, 1_008_000)

    assert clock.now_s() == 1.008
    assert edge.rejections.of(channels.ROBOT_STATE, "out-of-order") == 1


def test_a_well_formed_state_from_the_far_future_does_not_hold_robot_time() -> None:
    # a hostile (or stray) state with a plausible body and a utime hours ahead: before, robot
    # time jumped there and stayed, so every wait and timeout of the running tree went wrong
    lc = lcm.LCM("memq://")
    edge = GuardedEdge(lc)
    clock = RobotClock(edge)
    publish(lc, 5_000_000, 5_004_000, 9_000_000_000_000, 5_008_000, 5_012_000)

    assert clock.now_s() == 5.012
    assert edge.rejections.of(channels.ROBOT_STATE, "time-jump") == 1


def test_a_real_jump_of_the_robots_time_is_followed_after_a_run_of_states() -> None:
    lc = lcm.LCM("memq://")
    clock = RobotClock(GuardedEdge(lc))
    publish(lc, 5_000_000)
    later = 5_000_000 + round(10 * MAX_STEP_S * 1e6)  # e.g. a log played from further on
    publish(lc, *(later + k * TICK_US for k in range(9)))
    assert clock.now_s() == 5.0

    publish(lc, later + 9 * TICK_US)
    assert clock.now_s() == (later + 9 * TICK_US) / 1e6
