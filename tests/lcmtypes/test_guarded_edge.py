"""Tests of the guarded edge: every bad message is counted by channel and reason and dropped."""

from __future__ import annotations

import math
from typing import Any

import lcm
import pytest

from lcmtypes import channels, heartbeat_t, robot_state_estimate_t, sim_control_t, vector3d_t
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from lcmtypes.message_checks import MessageRefused, check_message
from lcmtypes.utime_order import UtimeOrder


def _state(utime: int = 1000, joints: int = 3) -> Any:
    state = robot_state_estimate_t()
    state.utime = utime
    state.num_joints = joints
    state.joint_names = [f"j{k}" for k in range(joints)]
    state.position = [0.1 * k for k in range(joints)]
    state.velocity = [0.0] * joints
    return state


def _handle_all(lc: Any) -> None:
    while lc.handle_timeout(0) > 0:
        pass


@pytest.fixture
def lc() -> lcm.LCM:
    return lcm.LCM("memq://")


def test_bad_messages_never_reach_the_handler_and_are_counted_by_reason(lc: lcm.LCM) -> None:
    edge = GuardedEdge(lc)
    received: list[Any] = []
    edge.subscribe(channels.ROBOT_STATE, lambda _c, message: received.append(message))
    good = _state().encode()
    nan_state = _state()
    nan_state.position[1] = math.nan
    inf_pose = _state()
    inf_pose.pelvis_pose.position.z = -math.inf
    no_joints = _state(joints=0).encode()
    # the int32 joint count sits just before the two booleans at the end
    negative_count = no_joints[:-6] + (-2).to_bytes(4, "big", signed=True) + no_joints[-2:]
    for data in (
        good[:5],  # shorter than a fingerprint
        good[:-4],  # truncated body
        good + b"\0\0",  # trailing bytes
        heartbeat_t().encode(),  # another type of the stack
        bytes(8) + good[8:],  # nobody's fingerprint
        nan_state.encode(),
        inf_pose.encode(),
        negative_count,
        _state(utime=-5).encode(),
        good,
    ):
        lc.publish(channels.ROBOT_STATE, data)
    _handle_all(lc)
    assert [message.utime for message in received] == [1000]
    assert edge.rejections.by_reason() == {
        "too-short": 1,
        "truncated": 1,
        "trailing-bytes": 1,
        "wrong-type": 1,
        "unknown-fingerprint": 1,
        "non-finite": 2,
        "malformed": 1,
        "out-of-range": 1,
    }
    assert edge.rejections.of(channels.ROBOT_STATE) == 9
    assert "ROBOT_STATE non-finite=2" in edge.rejections.summary()


def test_a_nested_non_finite_value_is_named_with_its_path() -> None:
    control = sim_control_t()
    control.force, control.point = vector3d_t(), vector3d_t()
    control.point.y = math.nan
    with pytest.raises(MessageRefused, match=r"sim_control_t\.point\.y holds nan") as caught:
        check_message(control)
    assert caught.value.reason == "non-finite"


def test_oversized_messages_are_dropped_before_decoding(lc: lcm.LCM) -> None:
    edge = GuardedEdge(lc)
    received: list[Any] = []
    edge.subscribe(channels.ROBOT_STATE, lambda _c, m: received.append(m), max_bytes=200)
    lc.publish(channels.ROBOT_STATE, _state(joints=40).encode())
    lc.publish(channels.ROBOT_STATE, _state(joints=2).encode())
    _handle_all(lc)
    assert len(received) == 1 and edge.rejections.of(reason="too-large") == 1


def test_a_handler_that_raises_costs_one_message_not_the_process(lc: lcm.LCM) -> None:
    edge = GuardedEdge(lc)
    seen: list[int] = []

    def handler(_channel: str, message: Any) -> None:
        if message.utime == 1:
            raise ValueError("utime 1 is refused here")
        if message.utime == 2:
            raise KeyError("a bug")
        if message.utime == 3:
            raise MessageRefused("unknown-frame", "no frame 'door_pnael'")
        seen.append(message.utime)

    edge.subscribe(channels.ROBOT_STATE, handler)
    for utime in (1, 2, 3, 4):
        lc.publish(channels.ROBOT_STATE, _state(utime).encode())
    _handle_all(lc)
    assert seen == [4]
    assert edge.rejections.by_reason() == {"refused": 1, "handler-error": 1, "unknown-frame": 1}
    assert "unknown-frame" in edge.last_rejection and "door_pnael" in edge.last_rejection


def test_in_order_refuses_replays_and_follows_a_restart(lc: lcm.LCM) -> None:
    edge = GuardedEdge(lc)
    seen: list[int] = []
    edge.subscribe(channels.ROBOT_STATE, lambda _c, m: seen.append(m.utime), in_order=True)
    for utime in (1000, 2000, 1000, 2000, 3000):
        lc.publish(channels.ROBOT_STATE, _state(utime).encode())
    _handle_all(lc)
    assert seen == [1000, 2000, 3000]
    assert edge.rejections.of(reason="out-of-order") == 2


def test_utime_order_takes_a_new_timeline_only_after_a_run_of_older_messages() -> None:
    order = UtimeOrder(restart_after=3)
    order.check(_state(5_000_000))
    passed = []
    for utime in (10, 20, 5_000_001, 30, 40, 50, 60):
        try:
            order.check(_state(utime))
            passed.append(utime)
        except MessageRefused:
            pass
    # live traffic (5_000_001) breaks the run of older ones; 30, 40, 50 then make a restart
    assert passed == [5_000_001, 50, 60]


def test_a_channel_without_a_known_type_needs_one(lc: lcm.LCM) -> None:
    with pytest.raises(ValueError, match="no message type for channel 'MY_CHANNEL'.*ROBOT_STATE"):
        GuardedEdge(lc).subscribe("MY_CHANNEL", lambda _c, _m: None)


def test_heartbeat_reports_the_edges_counts(lc: lcm.LCM) -> None:
    edge = GuardedEdge(lc)
    edge.subscribe(channels.ROBOT_STATE, lambda _c, _m: None)
    beats: list[Any] = []
    lc.subscribe(channels.HEARTBEAT, lambda _c, data: beats.append(heartbeat_t.decode(data)))
    heartbeat = HeartbeatPublisher(edge, "test", expected_rate_hz=1.0)
    lc.publish(channels.ROBOT_STATE, b"garbage!garbage!")
    _handle_all(lc)
    heartbeat.iteration(0.0, 0)
    heartbeat.iteration(1.0, 0)
    _handle_all(lc)
    assert beats[-1].messages_rejected == 1
    assert beats[-1].rejections == "ROBOT_STATE unknown-fingerprint=1"
    assert beats[-1].health == heartbeat_t.HEALTH_DEGRADED
    assert beats[-1].last_error.startswith("dropped ROBOT_STATE (unknown-fingerprint)")


def test_a_heartbeat_from_a_clock_just_below_zero_goes_out_as_zero_and_is_taken(
    lc: lcm.LCM,
) -> None:
    # an operator's estimate of robot time reads a little below 0 as the robot's clock starts
    listener = GuardedEdge(lc)
    beats: list[Any] = []
    listener.subscribe(channels.HEARTBEAT, lambda _c, message: beats.append(message))
    heartbeat = HeartbeatPublisher(GuardedEdge(lc), "operator", expected_rate_hz=1.0)
    heartbeat.iteration(0.0, -555_699)
    heartbeat.iteration(1.0, -555_699)
    _handle_all(lc)
    assert [beat.utime for beat in beats] == [0]
    assert listener.rejections.total == 0


def test_utime_order_with_a_max_step_refuses_a_jump_ahead_and_follows_a_run_of_them() -> None:
    order = UtimeOrder(restart_after=3, max_step_us=1_000_000)
    passed, refused = [], []
    for utime in (1_000, 2_000, 10**15, 3_000, 60_000_000, 60_004_000, 3_500, 60_008_000,
                  60_012_000, 60_016_000):
        try:
            order.check(_state(utime))
            passed.append(utime)
        except MessageRefused as error:
            refused.append((utime, error.reason))
    # live traffic (3_000, 3_500) breaks each run of far-ahead states; three in a row are a jump
    assert passed == [1_000, 2_000, 3_000, 3_500, 60_016_000]
    assert refused[0] == (10**15, "time-jump")
    assert {reason for _, reason in refused} == {"time-jump"}
