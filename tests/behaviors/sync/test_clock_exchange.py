"""Tests of the clock ping/pong protocol: matching pongs, peer liveness, and the wire mapping."""

from __future__ import annotations

import random

import pytest

from behaviors.sync.clock_exchange import ClockPinger, ClockPonger, PingRequest, PongReply
from lcmtypes.clock_ping_t import clock_ping_t
from lcmtypes.clock_pong_t import clock_pong_t

PINGER_ID = 0x1111_2222_3333_4444
ROBOT_ID = 0x5555_6666_7777_0001
OTHER_ID = 0x5555_6666_7777_0002
PEER_OFFSET_S = 3.0 * 3600.0


def answer(ponger: ClockPonger, ping: PingRequest, received_local_s: float) -> PongReply:
    """The ponger's reply to a ping received, and answered at once, at local received_local_s."""
    pong = ponger.reply(ping, received_local_s + PEER_OFFSET_S, received_local_s + PEER_OFFSET_S)
    assert pong is not None
    return pong


def test_pings_are_due_once_per_period_with_increasing_sequences() -> None:
    pinger = ClockPinger(PINGER_ID, period_s=0.2)
    assert pinger.due(10.0)
    first = pinger.make_ping(10.0)
    assert first == PingRequest(PINGER_ID, 0, 10.0)
    assert not pinger.due(10.1)
    assert pinger.due(10.2)
    assert pinger.make_ping(10.2).sequence == 1
    assert pinger.due(5.0)  # the local clock stepped back


def test_a_30_hz_loop_pings_at_5_hz_on_average_and_does_not_burst_after_a_stall() -> None:
    pinger = ClockPinger(PINGER_ID, period_s=0.2)
    sent = 0
    for tick in range(300):
        if pinger.due(tick / 30.0):
            pinger.make_ping(tick / 30.0)
            sent += 1
    assert 49 <= sent <= 51
    assert pinger.due(20.0)
    pinger.make_ping(20.0)
    assert not pinger.due(20.1)


def test_a_matching_pong_feeds_the_estimator_once() -> None:
    pinger = ClockPinger(PINGER_ID)
    ponger = ClockPonger(ROBOT_ID)
    pong = answer(ponger, pinger.make_ping(10.0), 10.002)
    assert pinger.on_pong(pong, 10.004)
    assert pinger.estimator.sample_count == 1
    assert pinger.estimator.offset(10.002) == pytest.approx(PEER_OFFSET_S, abs=1e-6)
    assert pinger.responder_id == ROBOT_ID
    assert not pinger.on_pong(pong, 10.005), "a duplicate pong must be ignored"
    assert pinger.estimator.sample_count == 1


def test_pongs_to_other_pingers_unknown_sequences_and_itself_are_ignored() -> None:
    pinger = ClockPinger(PINGER_ID)
    ping = pinger.make_ping(10.0)
    pong = answer(ClockPonger(ROBOT_ID), ping, 10.002)
    assert not pinger.on_pong(pong._replace(requester_id=OTHER_ID), 10.004)
    assert not pinger.on_pong(pong._replace(sequence=7), 10.004)
    assert not pinger.on_pong(pong._replace(sender_id=PINGER_ID), 10.004)
    assert pinger.estimator.sample_count == 0
    assert not pinger.peer_online(10.004)
    assert pinger.on_pong(pong, 10.004), "the genuine pong is still matched"


def test_forgotten_pings_are_not_matched() -> None:
    pinger = ClockPinger(PINGER_ID, max_outstanding=2)
    ponger = ClockPonger(ROBOT_ID)
    pings = [pinger.make_ping(10.0 + 0.2 * k) for k in range(3)]
    assert not pinger.on_pong(answer(ponger, pings[0], 10.5), 10.5)
    assert pinger.on_pong(answer(ponger, pings[2], 10.5), 10.5)


def test_a_peer_unheard_for_one_second_is_offline() -> None:
    pinger = ClockPinger(PINGER_ID)
    assert not pinger.peer_online(10.0)
    pinger.on_pong(answer(ClockPonger(ROBOT_ID), pinger.make_ping(10.0), 10.001), 10.002)
    assert pinger.peer_online(10.002)
    assert pinger.peer_online(10.9)
    assert not pinger.peer_online(11.002)
    assert pinger.last_heard_s == 10.002


def test_a_second_responder_is_ignored_while_the_first_is_online() -> None:
    pinger = ClockPinger(PINGER_ID)
    robot, other = ClockPonger(ROBOT_ID), ClockPonger(OTHER_ID)
    ping = pinger.make_ping(10.0)
    assert pinger.on_pong(answer(robot, ping, 10.001), 10.002)
    ping = pinger.make_ping(10.2)
    assert not pinger.on_pong(answer(other, ping, 10.201), 10.202)
    assert pinger.on_pong(answer(robot, ping, 10.201), 10.203), "the robot's pong still counts"
    assert pinger.estimator.sample_count == 2


def test_a_new_responder_takes_over_with_a_fresh_estimator_once_the_old_is_offline() -> None:
    pinger = ClockPinger(PINGER_ID)
    pinger.on_pong(answer(ClockPonger(ROBOT_ID), pinger.make_ping(10.0), 10.001), 10.002)
    restarted = ClockPonger(OTHER_ID)
    ping = pinger.make_ping(12.0)
    pong = restarted.reply(ping, 500.0, 500.0)
    assert pong is not None
    assert pinger.on_pong(pong, 12.002)
    assert pinger.responder_id == OTHER_ID
    assert pinger.estimator.sample_count == 1
    assert pinger.estimator.offset(12.001) == pytest.approx(500.0 - 12.001, abs=1e-6)


def test_a_fixed_peer_id_ignores_every_other_responder() -> None:
    pinger = ClockPinger(PINGER_ID, peer_id=ROBOT_ID)
    assert not pinger.on_pong(answer(ClockPonger(OTHER_ID), pinger.make_ping(10.0), 10.1), 10.2)
    assert not pinger.on_pong(answer(ClockPonger(OTHER_ID), pinger.make_ping(15.0), 15.1), 15.2)
    assert pinger.responder_id == ROBOT_ID


def test_the_ponger_copies_the_ping_and_ignores_its_own() -> None:
    ponger = ClockPonger(ROBOT_ID)
    ping = PingRequest(PINGER_ID, 42, 1.5)
    assert ponger.reply(ping, 2.0, 2.001) == PongReply(ROBOT_ID, PINGER_ID, 42, 1.5, 2.0, 2.001)
    assert ponger.reply(PingRequest(ROBOT_ID, 1, 1.5), 2.0, 2.0) is None
    with pytest.raises(ValueError):
        ponger.reply(ping, 2.0, 1.9)


def test_invalid_pinger_settings_are_refused() -> None:
    with pytest.raises(ValueError):
        ClockPinger(PINGER_ID, period_s=0.0)
    with pytest.raises(ValueError):
        ClockPinger(PINGER_ID, max_outstanding=0)


def test_the_tuples_map_one_to_one_onto_the_lcm_fields() -> None:
    # utime duplicates t1 (ping) or t3 (pong); t2..t4 of a ping and t4 of a pong are 0 on the wire.
    assert set(clock_ping_t.__slots__) == set(PingRequest._fields) | {"utime", "t2", "t3", "t4"}
    assert set(clock_pong_t.__slots__) == set(PongReply._fields) | {"utime", "t4"}


def test_pinger_and_ponger_over_a_drifting_link_keep_the_offset_within_bound() -> None:
    rng = random.Random(7)
    skew = 0.5

    def robot_clock(t_local: float) -> float:
        return -PEER_OFFSET_S + (1.0 + skew) * t_local

    pinger, ponger = ClockPinger(PINGER_ID), ClockPonger(ROBOT_ID)
    in_flight: list[tuple[float, PongReply]] = []
    now_s = 100.0
    while now_s < 160.0:
        if pinger.due(now_s):
            ping = pinger.make_ping(now_s)
            received_s = now_s + 0.0005 + rng.expovariate(1.0 / 0.003)
            sent_s = received_s + rng.uniform(0.0, 0.001)
            pong = ponger.reply(ping, robot_clock(received_s), robot_clock(sent_s))
            assert pong is not None
            in_flight.append((sent_s + rng.uniform(0.0001, 0.002), pong))
        for arrival_s, pong in [item for item in in_flight if item[0] <= now_s]:
            in_flight.remove((arrival_s, pong))
            assert pinger.on_pong(pong, now_s)
        estimate = pinger.estimator.estimate(now_s)
        if pinger.estimator.sample_count:
            true_offset_s = robot_clock(now_s) - now_s
            assert abs(estimate.offset_s - true_offset_s) <= estimate.error_bound_s, now_s
        now_s += 0.01
    assert pinger.peer_online(now_s)
    assert pinger.estimator.error_bound(now_s) < 0.02
    assert pinger.estimator.skew == pytest.approx(skew, abs=1e-3)
