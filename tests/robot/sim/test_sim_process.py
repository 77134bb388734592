"""Process-edge tests of the simulator's LCM adapter on memq://: lockstep, timeouts, SIM_CONTROL."""

from __future__ import annotations

import json
import math
from pathlib import Path

import lcm
import pytest

from lcmtypes import (
    channels,
    ground_truth_t,
    heartbeat_t,
    sim_control_t,
    sim_sensors_t,
    vector3d_t,
)
from robot.sim.sim_process import SimProcess, main
from robot.sim.simulation import Simulation


class _Inbox:
    def __init__(self, lc: lcm.LCM, channel: str) -> None:
        self.messages: list[bytes] = []
        lc.subscribe(channel, lambda _channel, data: self.messages.append(data))


class _ScriptedController:
    """Answers every SIM_SENSORS with a standing hold of the same utime, like a controller."""

    def __init__(self, lc: lcm.LCM, sim: Simulation, standing_hold, answer: bool = True) -> None:
        self.lc, self.sim, self.hold, self.answer = lc, sim, standing_hold, answer
        self.utimes: list[int] = []
        lc.subscribe(channels.SIM_SENSORS, self._on_sensors)

    def _on_sensors(self, _channel: str, data: bytes) -> None:
        utime = sim_sensors_t.decode(data).utime
        self.utimes.append(utime)
        if self.answer:
            self.lc.publish(channels.JOINT_COMMAND, self.hold(self.sim, utime).encode())


@pytest.fixture
def lc() -> lcm.LCM:
    return lcm.LCM("memq://")


@pytest.fixture(scope="module")
def sim() -> Simulation:
    return Simulation("flat")


def test_lockstep_ticks_advance_sim_time_by_exactly_n_steps(
    lc: lcm.LCM, sim: Simulation, standing_hold
) -> None:
    sim.reset()
    # a long timeout: if any tick waited for it the test would take minutes
    process = SimProcess(lc, sim, command_timeout_s=5.0)
    controller = _ScriptedController(lc, sim, standing_hold)
    truths = _Inbox(lc, channels.GROUND_TRUTH)
    ticks = 500
    assert process.run_ticks(ticks) == ticks
    assert sim.utime == ticks * 2000 and sim.tick == ticks
    assert controller.utimes == [k * 2000 for k in range(ticks)]
    assert process.commands_applied == ticks and process.command_timeouts == 0
    process.handle_pending()
    assert len(truths.messages) == ticks
    assert ground_truth_t.decode(truths.messages[-1]).pelvis_pose.position.z > 0.8


def test_a_missing_command_times_out_is_counted_and_the_sim_still_steps(
    lc: lcm.LCM, sim: Simulation, standing_hold
) -> None:
    sim.reset()
    process = SimProcess(lc, sim, command_timeout_s=0.01)
    _ScriptedController(lc, sim, standing_hold, answer=False)
    assert process.run_ticks(3) == 3
    assert process.command_timeouts == 3 and sim.utime == 6000


def test_stale_and_bad_commands_are_dropped_and_counted(
    lc: lcm.LCM, sim: Simulation, standing_hold
) -> None:
    sim.reset()
    process = SimProcess(lc, sim, command_timeout_s=0.01)
    stale = standing_hold(sim, 123_456)
    lc.publish(channels.JOINT_COMMAND, stale.encode())
    process.tick()
    assert process.stale_commands == 1 and process.command_timeouts == 1

    controller = _ScriptedController(lc, sim, standing_hold, answer=False)

    def answer_with_nan(_channel: str, data: bytes) -> None:
        command = standing_hold(sim, sim_sensors_t.decode(data).utime)
        command.kp = [math.nan] + list(command.kp[1:])
        lc.publish(channels.JOINT_COMMAND, command.encode())

    lc.subscribe(channels.SIM_SENSORS, answer_with_nan)
    lc.publish(channels.JOINT_COMMAND, b"garbage")
    assert process.run_ticks(2) == 2
    # NaN never passes the guarded edge: those ticks wait out the timeout on the held command
    assert process.decode_errors == 3 and process.commands_rejected == 0
    assert process.edge.rejections.of(channels.JOINT_COMMAND, "non-finite") == 2
    assert process.edge.rejections.of(channels.JOINT_COMMAND, "too-short") == 1
    assert process.command_timeouts == 3
    assert controller.utimes == [2000, 4000] and sim.utime == 6000


def _control(command: int, **fields: object) -> bytes:
    message = sim_control_t()
    message.command = command
    message.force, message.point = vector3d_t(), vector3d_t()
    for key, value in fields.items():
        setattr(message, key, value)
    return message.encode()


def test_sim_control_pauses_resumes_pushes_and_resets(
    lc: lcm.LCM, sim: Simulation, standing_hold
) -> None:
    sim.reset()
    process = SimProcess(lc, sim, command_timeout_s=1.0)
    controller = _ScriptedController(lc, sim, standing_hold)
    process.run_ticks(5)
    lc.publish(channels.SIM_CONTROL, _control(sim_control_t.PAUSE))
    assert process.run_ticks(3) == 0 and sim.utime == 10_000 and len(controller.utimes) == 5
    lc.publish(channels.SIM_CONTROL, _control(sim_control_t.RESUME))
    assert process.run_ticks(2) == 2 and sim.utime == 14_000

    force = vector3d_t()
    force.x = 200.0
    lc.publish(
        channels.SIM_CONTROL,
        _control(sim_control_t.PUSH, body_name="pelvis", force=force, duration_s=0.05),
    )
    process.handle_pending()
    assert len(sim.active_pushes) == 1
    lc.publish(
        channels.SIM_CONTROL, _control(sim_control_t.PUSH, body_name="nobody", duration_s=1.0)
    )
    process.handle_pending()
    assert process.control_errors == 1

    lc.publish(
        channels.SIM_CONTROL, _control(sim_control_t.RESET, world_name="door", random_seed=2)
    )
    process.handle_pending()
    assert sim.world == "door" and sim.utime == 0 and not sim.active_pushes
    assert process.run_ticks(1) == 1 and controller.utimes[-1] == 0


def test_the_heartbeat_is_named_sim(lc: lcm.LCM, sim: Simulation, standing_hold) -> None:
    sim.reset()
    now = [0.0]
    process = SimProcess(lc, sim, command_timeout_s=1.0, monotonic=lambda: now[0])
    _ScriptedController(lc, sim, standing_hold)
    beats = _Inbox(lc, channels.HEARTBEAT)
    for _ in range(3):
        process.tick()
        now[0] += 0.3
    process.handle_pending()
    beat = heartbeat_t.decode(beats.messages[-1])
    assert beat.process_name == "sim" and beat.utime == sim.utime


def test_realtime_applies_commands_without_waiting(
    lc: lcm.LCM, sim: Simulation, standing_hold
) -> None:
    sim.reset()
    process = SimProcess(lc, sim, realtime=True, command_timeout_s=5.0)
    lc.publish(channels.JOINT_COMMAND, standing_hold(sim, 999).encode())
    assert process.run_ticks(10) == 10
    assert process.commands_applied == 1 and process.command_timeouts == 0


class _SteppedClock:
    """A wall clock that moves ``step_s`` each time it is read."""

    def __init__(self, step_s: float) -> None:
        self.now_s, self.step_s = 100.0, step_s

    def __call__(self) -> float:
        self.now_s += self.step_s
        return self.now_s


@pytest.mark.parametrize("answer", [True, False], ids=["answered", "silent"])
def test_realtime_counts_every_tick_whose_command_missed_the_period(
    lc: lcm.LCM, sim: Simulation, standing_hold, answer: bool
) -> None:
    sim.reset()
    # each clock read moves 0.3 ms: an answer handled at once is well inside the 2 ms period
    clock = _SteppedClock(0.0003)
    process = SimProcess(lc, sim, realtime=True, monotonic=clock)
    _ScriptedController(lc, sim, standing_hold, answer=answer)
    assert process.run_ticks(20) == 20
    clock.step_s = 0.01
    process.deadlines.resolve_all(clock())
    report = process.deadlines.report()
    assert report.ticks == 20
    if answer:
        assert report.misses == 0 and len(report.latencies_s) == 20
        assert max(report.latencies_s) < 0.002
    else:
        assert report.misses == 20 and report.latencies_s == ()


def test_main_runs_a_short_lockstep_session(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setenv("LCM_DEFAULT_URL", "memq://")
    argv = ["--world", "door", "--param", "hinge=RIGHT", "--camera-rate", "0"]
    assert main(argv + ["--duration", "0.01", "--command-timeout", "0.001"]) == 0
    report = tmp_path / "deadlines.json"
    assert main(argv + ["--duration", "0.01", "--realtime", "--deadline-report", str(report)]) == 0
    summary = json.loads(report.read_text())
    # nobody answers; the last ticks, not yet due at exit, are left out
    assert summary["ticks"] >= 2 and summary["misses"] == summary["ticks"]
    assert main(["--param", "nokey"]) == 2
    assert main(["--world", "door", "--param", "hinge=UP"]) == 2
