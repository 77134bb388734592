"""The AI2R command edge on memq://: commands reach the next tick once; bad ones are dropped."""

from __future__ import annotations

import logging

import lcm
import pytest

from lcmtypes import ai2r_command_t, channels, heartbeat_t
from robot.behavior.ai2r_command_inbox import AI2RCommandInbox
from robot.behavior.execution_context import ExecutionContext


def _handle_all(lc: lcm.LCM) -> None:
    while lc.handle_timeout(0) > 0:
        pass


def test_commands_are_handed_to_the_next_tick_once() -> None:
    lc = lcm.LCM("memq://")
    inbox = AI2RCommandInbox(lc)
    message = ai2r_command_t()
    message.request_id = 4
    message.targets = ["Pick"]
    message.num_targets = 1
    lc.publish(channels.AI2R_COMMAND, message.encode())
    _handle_all(lc)
    context = ExecutionContext()
    inbox.fill(context)
    assert [command.request_id for command in context.ai2r_commands] == [4]
    assert context.ai2r_commands[0].targets == ["Pick"]
    inbox.fill(context)
    assert context.ai2r_commands == []


def test_malformed_and_foreign_messages_are_dropped_counted_and_logged(
    caplog: pytest.LogCaptureFixture,
) -> None:
    lc = lcm.LCM("memq://")
    inbox = AI2RCommandInbox(lc)
    lc.publish(channels.AI2R_COMMAND, heartbeat_t().encode())
    lc.publish(channels.AI2R_COMMAND, ai2r_command_t().encode()[:-3])
    with caplog.at_level(logging.WARNING):
        _handle_all(lc)
    assert inbox.dropped == 2
    context = ExecutionContext()
    inbox.fill(context)
    assert context.ai2r_commands == []
    lines = [record.getMessage() for record in caplog.records]
    assert lines[0].startswith("dropped AI2R_COMMAND (wrong-type): ai2r_command_t: got a ")
    assert "heartbeat_t message" in lines[0]
    assert lines[1].startswith("dropped AI2R_COMMAND (truncated): ai2r_command_t")
