"""Tests of Notification: one-shot requests applied exactly once on the robot."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from behaviors.fields.notification import Notification

OPERATOR_A, OPERATOR_B = 11, 22


def taken(robot: Notification) -> int:
    count = 0
    while robot.take():
        count += 1
    return count


def test_local_requests_are_counted() -> None:
    operator = Notification()
    assert [operator.request(), operator.request()] == [1, 2]
    assert operator.pending == 2


def test_a_received_request_is_applied_once() -> None:
    robot = Notification()
    robot.receive(OPERATOR_A, 0)
    robot.receive(OPERATOR_A, 1)
    assert robot.pending == 1
    assert robot.take() is True
    assert robot.take() is False


def test_the_same_count_received_again_is_not_replayed() -> None:
    robot = Notification()
    robot.receive(OPERATOR_A, 0)
    robot.receive(OPERATOR_A, 3)
    assert taken(robot) == 3
    for _ in range(5):  # later snapshots keep carrying the old count
        robot.receive(OPERATOR_A, 3)
        assert robot.take() is False


def test_an_older_count_after_a_newer_one_is_not_replayed() -> None:
    robot = Notification()
    robot.receive(OPERATOR_A, 0)
    robot.receive(OPERATOR_A, 4)
    robot.receive(OPERATOR_A, 2)
    assert taken(robot) == 4


def test_requests_of_two_operators_at_once_are_both_applied() -> None:
    robot = Notification()
    robot.receive(OPERATOR_A, 0)
    robot.receive(OPERATOR_B, 0)
    robot.receive(OPERATOR_A, 1)
    robot.receive(OPERATOR_B, 1)
    assert taken(robot) == 2


def test_a_sender_heard_first_starts_from_its_count() -> None:
    # a restarted robot must not replay requests an earlier robot already applied
    robot = Notification()
    robot.receive(OPERATOR_A, 7)
    assert robot.take() is False
    robot.receive(OPERATOR_A, 8)
    assert taken(robot) == 1


def test_the_robots_own_requests_are_taken_too() -> None:
    robot = Notification()
    robot.request()
    assert taken(robot) == 1


@given(st.lists(st.integers(0, 6), min_size=1, max_size=30))
def test_every_request_is_applied_exactly_once_whatever_arrives(counts: list[int]) -> None:
    # an operator's count only grows; the robot sees any subsequence, duplicated and reordered
    robot = Notification()
    robot.receive(OPERATOR_A, 0)
    applied = 0
    for count in counts:
        robot.receive(OPERATOR_A, count)
        applied += taken(robot)
    assert applied == max(counts)
