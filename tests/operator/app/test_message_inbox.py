"""The inbox's heartbeats: one row per process (name, host, pid), restarts replacing old rows."""

from __future__ import annotations

import lcm
from operator_ui.app.message_inbox import REPLACED_AFTER_S, MessageInbox

from lcmtypes import channels, heartbeat_t
from lcmtypes.guarded_edge import GuardedEdge


class Clock:
    def __init__(self) -> None:
        self.now_s = 100.0

    def __call__(self) -> float:
        return self.now_s


def beat(lc: lcm.LCM, name: str, pid: int, rate_hz: float = 30.0) -> None:
    message = heartbeat_t()
    message.process_name, message.hostname, message.pid = name, "host-a", pid
    message.rate_hz, message.expected_rate_hz = rate_hz, 30.0
    lc.publish(channels.HEARTBEAT, message.encode())
    lc.handle_timeout(100)


def test_two_apps_of_one_name_are_two_rows_and_a_restart_replaces_the_silent_row() -> None:
    lc = lcm.LCM("memq://")
    clock = Clock()
    inbox = MessageInbox(GuardedEdge(lc), clock)
    beat(lc, "operator", 11, rate_hz=10.0)
    clock.now_s += 0.2
    beat(lc, "operator", 12, rate_hz=20.0)
    assert sorted(inbox.heartbeats) == [("operator", "host-a", 11), ("operator", "host-a", 12)]
    assert inbox.heartbeat("operator").rate_hz == 20.0  # the newest of that name
    clock.now_s += 1.0
    beat(lc, "operator", 12)
    assert len(inbox.heartbeats) == 2  # pid 11 was heard a second ago: still its own row
    clock.now_s += REPLACED_AFTER_S + 0.1
    beat(lc, "operator", 13)
    assert sorted(inbox.heartbeats) == [("operator", "host-a", 13)]
    assert inbox.heartbeat("behavior") is None
