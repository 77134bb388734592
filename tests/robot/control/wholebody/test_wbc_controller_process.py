"""bin/controller's LCM edge on memq://: replies per state, bad messages, silence."""

from __future__ import annotations

import lcm
import pytest

from lcmtypes import (
    channels,
    controller_mode_t,
    controller_status_t,
    joint_command_t,
    neck_trajectory_t,
)
from robot.control.wholebody.controller_process import ControllerProcess
from robot.estimation.state_estimator import StateEstimator
from robot.model.robot_description import RobotDescription
from robot.sim.simulation import Simulation


class _Clock:
    def __init__(self) -> None:
        self.now_s = 0.0

    def __call__(self) -> float:
        return self.now_s


@pytest.fixture()
def rig(description: RobotDescription) -> tuple[lcm.LCM, ControllerProcess, _Clock, list]:
    lc = lcm.LCM("memq://")
    clock = _Clock()
    process = ControllerProcess(lc, description, monotonic=clock, state_timeout_s=0.5)
    received: list[tuple[str, bytes]] = []
    for channel in (channels.JOINT_COMMAND, channels.CONTROLLER_STATUS):
        lc.subscribe(channel, lambda c, d: received.append((c, d)))
    return lc, process, clock, received


def _state(description: RobotDescription) -> bytes:
    sim = Simulation("flat", description=description)
    return StateEstimator(description).update(sim.sensors_message()).encode()


def test_each_state_gets_a_joint_command_of_its_utime_and_a_status(
    rig: tuple, description: RobotDescription
) -> None:
    lc, process, _, received = rig
    lc.publish(channels.ROBOT_STATE, _state(description))
    while lc.handle_timeout(0) > 0:
        pass
    commands = [joint_command_t.decode(d) for c, d in received if c == channels.JOINT_COMMAND]
    statuses = [controller_status_t.decode(d) for c, d in received if c == "CONTROLLER_STATUS"]
    assert len(commands) == 1 and commands[0].utime == 0 and commands[0].num_joints == 38
    assert statuses[0].mode == controller_mode_t.WALKING


def test_bad_bytes_and_refused_commands_are_counted_not_fatal(
    rig: tuple, description: RobotDescription
) -> None:
    lc, process, _, received = rig
    lc.publish(channels.ROBOT_STATE, b"\x00\x01garbage")
    lc.publish(channels.ROBOT_STATE, _state(description))
    lc.publish(channels.CONTROLLER_NECK_TRAJECTORY, neck_trajectory_t().encode())
    while lc.handle_timeout(0) > 0:
        pass
    assert process.bad_messages == 1 and process.rejected == 1
    assert process.session.last_rejection.startswith("CONTROLLER_NECK_TRAJECTORY: neck")
    assert any(c == channels.JOINT_COMMAND for c, _ in received)


def test_a_silent_state_damps_the_drives_for_the_next_tick(
    rig: tuple, description: RobotDescription
) -> None:
    lc, process, clock, received = rig
    lc.publish(channels.ROBOT_STATE, _state(description))
    while lc.handle_timeout(0) > 0:
        pass
    received.clear()
    clock.now_s = 0.6
    process.check_state_timeout()
    while lc.handle_timeout(0) > 0:
        pass
    commands = [joint_command_t.decode(d) for c, d in received if c == channels.JOINT_COMMAND]
    assert len(commands) == 1 and commands[0].utime == 1
    assert max(commands[0].kd) > 0.0 and not any(commands[0].torque)
    assert process.session.mode == controller_mode_t.DAMPING
    assert process.session.mode_reason == "stale state: no ROBOT_STATE for 0.60 s"
