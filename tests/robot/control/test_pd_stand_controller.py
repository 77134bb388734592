"""The joint-PD stand keeps the simulated humanoid up, with the controller in the loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.control.pd_stand import PdStandController, PdStandError
from robot.sim import Simulation


@pytest.fixture(scope="module")
def sim() -> Simulation:
    return Simulation("flat", 0)


@pytest.fixture(scope="module")
def controller(sim: Simulation) -> PdStandController:
    return PdStandController(sim.description)


def test_the_robot_stands_five_seconds_with_the_controller_in_the_loop(
    sim: Simulation, controller: PdStandController
) -> None:
    sim.reset()
    start_height_m = sim.body_position_m("pelvis")[2]
    heights_m = []
    while sim.time_s < 5.0 - 1e-9:
        sim.apply(controller.command(sim.sensors_message()))
        sim.step()
        heights_m.append(sim.body_position_m("pelvis")[2])
    assert max(abs(h - start_height_m) for h in heights_m) < 0.03
    assert math.isclose(sim.time_s, 5.0, abs_tol=1e-9)


def test_the_command_answers_the_sensor_utime_on_every_actuated_joint(
    sim: Simulation, controller: PdStandController
) -> None:
    sim.reset()
    sensors = sim.sensors_message(utime=123456)
    command = controller.command(sensors)
    assert command.utime == 123456
    assert tuple(command.joint_names) == sim.actuated_joint_names
    assert command.num_joints == len(command.torque) == len(command.kp) == len(command.kd)
    legs = [command.joint_names.index(n) for n in sim.description.joint_group("left_leg")]
    assert all(command.kp[i] == 1500.0 and command.kd[i] == 40.0 for i in legs)


def test_gravity_compensation_balances_the_standing_robot(
    sim: Simulation, controller: PdStandController
) -> None:
    sim.reset()
    sensors = sim.sensors_message()
    torques = np.array(controller.command(sensors).torque)
    knees = [controller.joint_names.index(n) for n in ("left_knee", "right_knee")]
    # each knee carries about half the upper body: a sizeable torque, the same on both sides
    assert np.all(np.abs(torques[knees]) > 5.0)
    assert torques[knees[0]] == pytest.approx(torques[knees[1]], rel=0.05)
    plain = PdStandController(sim.description, gravity_compensation=False).command(sensors)
    assert np.allclose(plain.torque, 0.0)


def test_the_feed_forward_keeps_the_total_torque_within_the_effort_limits(
    sim: Simulation, controller: PdStandController
) -> None:
    sim.reset()
    sensors = sim.sensors_message()
    sensors.position = [p + 0.5 for p in sensors.position]
    command = controller.command(sensors)
    q = np.array(sensors.position)[
        [sim.description.joint_names.index(n) for n in controller.joint_names]
    ]
    total = np.array(command.torque) + np.array(command.kp) * (np.array(command.position) - q)
    assert np.all(np.abs(total) <= controller.effort_limits + 1e-9)


def test_an_unusable_sensor_message_is_refused_with_the_reason(
    sim: Simulation, controller: PdStandController
) -> None:
    sensors = sim.sensors_message()
    sensors.position = [*sensors.position[:-1], math.nan]
    with pytest.raises(PdStandError, match="not finite"):
        controller.command(sensors)
    sensors = sim.sensors_message()
    sensors.joint_names = ["left_knee_typo", *sensors.joint_names[1:]]
    with pytest.raises(PdStandError, match="unknown joint 'left_knee_typo'; known: "):
        controller.command(sensors)
    sensors = sim.sensors_message()
    sensors.imu_orientation.w = 0.0
    with pytest.raises(PdStandError, match="unit quaternion"):
        controller.command(sensors)
