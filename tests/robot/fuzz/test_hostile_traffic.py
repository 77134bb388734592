"""Tests of the hostile traffic: each kind is what it says, and the guarded edge drops it."""

from __future__ import annotations

from collections import Counter
from typing import Any

import lcm
import pytest

from lcmtypes import channels, robot_state_estimate_t
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.message_checks import MessageRefused, check_message
from robot.fuzz import KINDS, HostileTraffic

# a message of these kinds can never decode and pass the checks
ALWAYS_DROPPED = {"random-bytes", "truncated", "oversized", "wrong-type"}


def test_the_same_seed_gives_the_same_stream() -> None:
    first = HostileTraffic(channels.CHANNEL_TYPES, seed=7)
    second = HostileTraffic(channels.CHANNEL_TYPES, seed=7)
    assert [first.next() for _ in range(50)] == [second.next() for _ in range(50)]


def test_every_kind_comes_and_is_dropped_at_the_edge() -> None:
    lc = lcm.LCM("memq://")
    edge = GuardedEdge(lc)
    passed: list[tuple[str, Any]] = []
    for channel in channels.CHANNEL_TYPES:
        edge.subscribe(channel, lambda c, m: passed.append((c, m)))
    traffic = HostileTraffic(
        channels.CHANNEL_TYPES, seed=3, kinds=[k for k in KINDS if k != "replay"]
    )
    sent: Counter[str] = Counter()
    kinds_of_passed: Counter[str] = Counter()
    for _ in range(3000):
        message = traffic.next()
        sent[message.kind] += 1
        before = len(passed)
        lc.publish(message.channel, message.data)
        while lc.handle_timeout(0) > 0:
            pass
        if len(passed) > before:
            kinds_of_passed[message.kind] += 1
    assert set(sent) == set(KINDS) - {"replay"}
    assert not (set(kinds_of_passed) & ALWAYS_DROPPED), kinds_of_passed
    # a garbage body or a corrupted count can by chance still be a valid message, rarely
    assert sum(kinds_of_passed.values()) < 0.05 * sum(sent.values()), kinds_of_passed
    assert edge.rejections.total + len(passed) == sum(sent.values())


def test_hostile_messages_of_a_type_with_floats_carry_a_bad_value() -> None:
    traffic = HostileTraffic({channels.ROBOT_STATE: "robot_state_estimate_t"}, seed=1)
    for _ in range(100):
        message = traffic._hostile(robot_state_estimate_t)
        with pytest.raises(MessageRefused):
            check_message(message)


def test_replays_come_from_the_capture() -> None:
    captured = [(channels.ROBOT_STATE, b"captured-bytes")]
    traffic = HostileTraffic(channels.CHANNEL_TYPES, seed=1, captured=captured, kinds=["replay"])
    assert traffic.next() == (channels.ROBOT_STATE, b"captured-bytes", "replay")


def test_unknown_kinds_are_named() -> None:
    with pytest.raises(ValueError, match="unknown kinds \\['nan'\\]; known: random-bytes"):
        HostileTraffic(channels.CHANNEL_TYPES, kinds=["nan"])
