"""Tests of the launch supervisor: start order, readiness, heartbeat states, restart limit."""

from __future__ import annotations

import pytest

from robot.launch.process_spec import ProcessSpec
from robot.launch.supervisor import ProcessState, Supervisor


def lockstep_set() -> list[ProcessSpec]:
    return [
        ProcessSpec("controller", ("c",), ready_banner="-> JOINT_COMMAND"),
        ProcessSpec("estimator", ("e",)),
        ProcessSpec("sim", ("s",), after=("controller", "estimator")),
    ]


def test_a_process_starts_only_after_the_ones_it_waits_for_are_ready() -> None:
    supervisor = Supervisor(lockstep_set())
    assert supervisor.due_starts(0.0) == ["controller", "estimator"]
    supervisor.started("controller", 10, 0.0)
    supervisor.started("estimator", 11, 0.0)
    assert supervisor.due_starts(0.1) == []  # the controller has not said it listens

    supervisor.output("controller", "controller: ROBOT_STATE -> JOINT_COMMAND on memq://")

    assert supervisor.due_starts(0.2) == ["sim"]


def test_heartbeats_report_running_and_health_changes_once_each() -> None:
    supervisor = Supervisor(lockstep_set())
    supervisor.started("estimator", 11, 0.0)

    lines = supervisor.heartbeat(11, 0, 500.0, "", 1.0)
    lines += supervisor.heartbeat(11, 0, 499.0, "", 1.5)
    lines += supervisor.heartbeat(11, 1, 200.0, "bad SIM_SENSORS message", 2.0)
    lines += supervisor.heartbeat(11, 1, 200.0, "another error", 2.5)

    assert lines == [
        "estimator: running, 500 Hz, ok",
        "estimator: running, 200 Hz, degraded (bad SIM_SENSORS message)",
    ]
    assert supervisor.heartbeat(99, 0, 1.0, "", 3.0) == []  # not one of ours


def test_a_silent_process_is_reported_stale_then_running_again() -> None:
    supervisor = Supervisor(lockstep_set(), stale_after_s=2.0)
    supervisor.started("estimator", 11, 0.0)
    supervisor.heartbeat(11, 0, 500.0, "", 1.0)

    assert supervisor.check(2.5) == []
    assert supervisor.check(3.5) == ["estimator: no heartbeat for 2.5 s (pid 11 still runs)"]
    assert supervisor.processes["estimator"].state is ProcessState.STALE
    assert supervisor.heartbeat(11, 0, 500.0, "", 4.0) == ["estimator: running, 500 Hz, ok"]


def test_a_process_silent_too_long_though_alive_is_killed_and_restarted_within_the_limit(
) -> None:
    supervisor = Supervisor(
        lockstep_set(), max_restarts=1, stale_after_s=2.0, restart_stale_after_s=6.0
    )
    supervisor.started("estimator", 11, 0.0)
    supervisor.heartbeat(11, 0, 500.0, "", 1.0)
    supervisor.check(3.5)  # stale
    assert supervisor.check(7.0) == [] and supervisor.hung() == []

    assert supervisor.check(7.5) == [
        "estimator: no heartbeat for 6.5 s though pid 11 runs: killing it to restart it"
    ]
    assert supervisor.hung() == ["estimator"]
    assert supervisor.heartbeat(11, 0, 500.0, "", 7.6) == []  # too late: it is being killed
    assert supervisor.exited("estimator", -9, 7.7) == [
        "estimator: exited (killed by signal 9); restarting in 1 s (restart 1 of 1)"
    ]
    assert supervisor.hung() == []
    supervisor.started("estimator", 12, 8.7)
    supervisor.heartbeat(12, 0, 500.0, "", 9.0)

    assert supervisor.check(15.5)[-1] == (
        "estimator: no heartbeat for 6.5 s; not restarting: it has used all 1 restarts"
    )
    assert supervisor.check(20.0) == [] and supervisor.hung() == []  # said once, left running
    assert supervisor.processes["estimator"].state is ProcessState.STALE
    assert supervisor.heartbeat(12, 0, 500.0, "", 21.0) == ["estimator: running, 500 Hz, ok"]


def test_the_stale_restart_time_must_exceed_the_stale_time() -> None:
    with pytest.raises(ValueError, match="must exceed the 2.5 s"):
        Supervisor(lockstep_set(), stale_after_s=2.5, restart_stale_after_s=2.0)


def test_an_exited_process_restarts_after_the_delay_until_the_limit() -> None:
    supervisor = Supervisor(lockstep_set(), max_restarts=2, restart_delay_s=1.0)
    supervisor.started("estimator", 11, 0.0)

    assert supervisor.exited("estimator", -9, 5.0) == [
        "estimator: exited (killed by signal 9); restarting in 1 s (restart 1 of 2)"
    ]
    assert "estimator" not in supervisor.due_starts(5.5)
    assert "estimator" in supervisor.due_starts(6.0)
    assert supervisor.started("estimator", 12, 6.0) == [
        "estimator: restarted (pid 12, restart 1 of 2)"
    ]
    supervisor.exited("estimator", 1, 7.0)
    supervisor.started("estimator", 13, 8.0)

    assert supervisor.exited("estimator", 1, 9.0) == [
        "estimator: exited (exit status 1); not restarting: it has used all 2 restarts"
    ]
    assert "estimator" not in supervisor.due_starts(20.0)
    assert supervisor.processes["estimator"].state is ProcessState.GAVE_UP


def test_once_stopping_exits_are_stops_and_nothing_starts() -> None:
    supervisor = Supervisor(lockstep_set())
    supervisor.started("estimator", 11, 0.0)
    supervisor.stop()

    assert supervisor.exited("estimator", 0, 1.0) == ["estimator: stopped (exit status 0)"]
    assert supervisor.due_starts(10.0) == []
