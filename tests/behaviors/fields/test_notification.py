"""Tests of Notification: one-shot requests applied exactly once on the robot."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from behaviors.fields.notification import Notification


def test_local_requests_get_increasing_sequence_numbers() -> None:
    operator = Notification()
    assert [operator.request(), operator.request()] == [1, 2]
    assert operator.pending


def test_a_received_request_is_applied_once() -> None:
    robot = Notification()
    robot.receive(1)
    assert robot.pending
    assert robot.poll() is True
    assert robot.poll() is False
    assert not robot.pending


def test_the_same_sequence_received_again_is_not_replayed() -> None:
    robot = Notification()
    robot.receive(3)
    robot.poll()
    for _ in range(5):  # later snapshots keep carrying the old request
        robot.receive(3)
        assert robot.poll() is False


def test_an_older_sequence_after_a_newer_one_is_not_replayed() -> None:
    robot = Notification()
    robot.receive(4)
    robot.poll()
    robot.receive(2)
    assert robot.poll() is False


def test_a_request_after_an_applied_one_gets_a_newer_number() -> None:
    robot = Notification()
    robot.receive(5)
    robot.poll()
    assert robot.request() == 6


def test_a_new_request_from_an_operator_reaches_the_robot_once() -> None:
    operator, robot = Notification(), Notification()
    operator.receive(robot.requested)
    robot.receive(operator.request())
    applied = 0
    for _ in range(3):
        robot.receive(operator.requested)
        applied += robot.poll()
    assert applied == 1


@given(st.lists(st.integers(0, 6), max_size=30))
def test_each_new_sequence_number_is_applied_exactly_once(received: list[int]) -> None:
    robot = Notification()
    applied, highest = 0, 0
    expected = 0
    for sequence in received:
        robot.receive(sequence)
        applied += robot.poll()
        if sequence > highest:
            highest, expected = sequence, expected + 1
    assert applied == expected
    assert robot.applied == highest
