"""Tests of the MuJoCo wrapper: start pose, sensors, commands, pushes, the door latch, reset."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lcmtypes import joint_command_t
from robot.model.door_latch import DOOR_HINGE_JOINT, DOOR_LEVER_JOINT
from robot.model.model_errors import UnknownNameError
from robot.sim.sim_errors import CommandRejectedError
from robot.sim.simulation import Simulation


@pytest.fixture(scope="module")
def flat() -> Simulation:
    return Simulation("flat")


def test_the_robot_starts_standing_with_the_soles_on_the_floor(flat: Simulation) -> None:
    flat.reset()
    model, data = flat.model, flat.data
    for side in ("left", "right"):
        assert data.site_xpos[model.site(f"{side}_sole").id][2] == pytest.approx(0.0, abs=1e-9)
    posture = dict(zip(flat.description.joint_names, flat.description.standing_posture))
    assert flat.joint_position("left_knee") == pytest.approx(posture["left_knee"])
    assert flat.time_s == 0.0 and flat.tick == 0


def test_sensors_report_data_qpos_and_the_imu_at_rest(flat: Simulation, standing_hold) -> None:
    flat.reset()
    flat.apply(standing_hold(flat, 0))
    for _ in range(100):
        flat.step()
    message = flat.sensors_message()
    assert message.utime == 200_000 and message.tick == 100
    assert list(message.joint_names) == list(flat.description.joint_names)
    expected = [flat.data.qpos[flat.model.joint(n).qposadr[0]] for n in message.joint_names]
    assert message.position == pytest.approx(expected, abs=0.0)
    orientation = message.imu_orientation
    assert abs(orientation.w) == pytest.approx(1.0, abs=1e-3)
    # the accelerometer reads the specific force: about +g upwards in a barely moving pelvis
    assert message.imu_linear_acceleration.z == pytest.approx(9.81, abs=2.0)


def test_a_pd_hold_keeps_the_robot_standing_for_one_second(flat: Simulation, standing_hold) -> None:
    flat.reset()
    flat.apply(standing_hold(flat, 0))
    lowest_m = math.inf
    for _ in range(round(1.0 / flat.timestep_s)):
        flat.step()
        lowest_m = min(lowest_m, float(flat.body_position_m("pelvis")[2]))
    assert flat.time_s == pytest.approx(1.0)
    assert lowest_m > 0.8
    sensors = flat.sensors_message()
    # both feet carry the robot: the ankle sensors see about half its weight each
    weight_n = flat.description.total_mass_kg * 9.81
    for wrench in (sensors.left_ankle_wrench, sensors.right_ankle_wrench):
        assert 0.2 * weight_n < abs(wrench.force.z) < 0.8 * weight_n
    truth = flat.ground_truth_message()
    assert truth.pelvis_pose.position.z == pytest.approx(flat.body_position_m("pelvis")[2])
    assert "left_sole_front_left" not in truth.body_names  # bodies, not geoms
    assert "pelvis" in truth.body_names


def test_motor_torques_are_clamped_to_the_force_range(flat: Simulation) -> None:
    flat.reset()
    command = joint_command_t()
    command.num_joints = 1
    command.joint_names = ["neck_yaw"]
    command.torque, command.position, command.velocity = [1000.0], [0.0], [0.0]
    command.kp, command.kd = [0.0], [0.0]
    flat.apply(command)
    flat.step()
    assert flat.sensors_message().torque[flat.description.joint_index("neck_yaw")] == 10.0


def _command(names: list[str], torque: list[float]) -> joint_command_t:
    command = joint_command_t()
    command.num_joints = len(names)
    command.joint_names = names
    command.torque = torque
    command.position = [0.0] * len(names)
    command.velocity = [0.0] * len(names)
    command.kp = [0.0] * len(names)
    command.kd = [0.0] * len(names)
    return command


@pytest.mark.parametrize(
    ("command", "message"),
    [
        (_command(["left_knee", "left_kneee"], [1.0, 1.0]), "did you mean 'left_knee'"),
        (_command(["right_gripper_right_finger"], [1.0]), "unknown actuated joint"),
        (_command(["left_knee"], [math.nan]), "torque is not finite for left_knee"),
        (_command(["left_knee", "left_knee"], [1.0, 1.0]), "more than once"),
    ],
)
def test_bad_commands_are_refused_and_nothing_is_applied(
    flat: Simulation, command: joint_command_t, message: str
) -> None:
    flat.reset()
    flat.apply(_command(["neck_yaw"], [3.0]))
    with pytest.raises(CommandRejectedError, match=message):
        flat.apply(command)
    torques = flat.joint_torques_nm()
    assert torques[flat.actuated_joint_names.index("neck_yaw")] == 3.0
    assert np.count_nonzero(torques) == 1


def test_a_command_with_inconsistent_lengths_is_refused(flat: Simulation) -> None:
    command = _command(["left_knee"], [1.0])
    command.kp = []
    with pytest.raises(CommandRejectedError, match=r"kp\[0\]"):
        flat.apply(command)


def test_a_push_moves_the_pelvis_along_the_force_for_its_duration(flat: Simulation) -> None:
    flat.reset()
    flat.push("pelvis", (300.0, 0.0, 0.0), duration_s=0.1)
    for _ in range(50):
        flat.step()
    twist_x = flat.ground_truth_message().pelvis_twist.linear.x
    assert twist_x > 0.2
    assert not flat.active_pushes  # over after its 0.1 s
    with pytest.raises(UnknownNameError, match="did you mean 'pelvis'"):
        flat.push("pelvsi", (1.0, 0.0, 0.0), 0.1)


def test_pause_stops_time_and_reset_starts_over(flat: Simulation) -> None:
    flat.reset()
    flat.step()
    flat.pause()
    assert flat.step() is False and flat.tick == 1
    flat.resume()
    assert flat.step() is True and flat.utime == 4000
    flat.reset()
    assert flat.utime == 0 and flat.tick == 0 and flat.joint_position("left_knee") == 0.6


def test_reset_can_load_another_world() -> None:
    sim = Simulation("flat")
    sim.reset(world="table", seed=3)
    assert sim.world == "table" and sim.seed == 3
    assert "cup" in sim.ground_truth_message().body_names


@pytest.mark.parametrize("hinge", ["LEFT", "RIGHT"])
@pytest.mark.parametrize("opening", ["PUSH", "PULL"])
def test_the_latch_holds_the_door_until_the_lever_is_turned(
    hinge: str, opening: str, standing_hold
) -> None:
    sim = Simulation("door", seed=1, hinge=hinge, opening=opening)
    sim.apply(standing_hold(sim, 0))
    h = 1.0 if hinge == "LEFT" else -1.0
    o = 1.0 if opening == "PUSH" else -1.0
    # at the free edge, 0.8 m from the hinge, in the opening direction (the door frame is
    # yawed a few degrees at most, so world x is close enough)
    edge = (0.0, -h * 0.8, 1.0)
    sim.push("door_panel", (o * 40.0, 0.0, 0.0), duration_s=3.0, point_in_body_m=edge)
    for _ in range(250):
        sim.step()
    assert sim.latch_engaged is True
    assert abs(sim.joint_position(DOOR_HINGE_JOINT)) < 0.01

    lever_dof = sim.model.joint(DOOR_LEVER_JOINT).dofadr[0]
    sim.data.qfrc_applied[lever_dof] = 2.0  # a hand pressing the lever down
    for _ in range(500):
        sim.step()
    assert sim.joint_position(DOOR_LEVER_JOINT) > 0.45
    assert sim.latch_engaged is False
    assert sim.joint_position(DOOR_HINGE_JOINT) > 0.2
    truth = sim.ground_truth_message()
    assert DOOR_HINGE_JOINT in truth.world_joint_names


def test_a_door_that_starts_open_starts_unlatched_and_a_closed_one_latched() -> None:
    sim = Simulation("door", seed=1, start_open_deg=25.0)
    assert sim.joint_position(DOOR_HINGE_JOINT) == pytest.approx(np.radians(25.0))
    assert sim.latch_engaged is False
    sim.reset()
    assert sim.joint_position(DOOR_HINGE_JOINT) == pytest.approx(np.radians(25.0))
    assert Simulation("door", seed=1).latch_engaged is True


def test_an_open_door_starts_unlatched_at_its_angle_and_rests_there(standing_hold) -> None:
    sim = Simulation("door", seed=1, hinge="RIGHT", opening="PULL", open_angle_deg=40.0)
    assert sim.joint_position(DOOR_HINGE_JOINT) == pytest.approx(math.radians(40.0))
    sim.apply(standing_hold(sim, 0))
    for _ in range(250):
        sim.step()
    assert sim.latch_engaged is False
    assert sim.joint_position(DOOR_HINGE_JOINT) == pytest.approx(math.radians(40.0), abs=0.01)
    sim.reset()
    assert sim.joint_position(DOOR_HINGE_JOINT) == pytest.approx(math.radians(40.0))
