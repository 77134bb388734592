"""Process-edge tests of the estimator's LCM adapter on memq://."""

from __future__ import annotations

import lcm
import pytest

from lcmtypes import channels, robot_state_estimate_t, sim_sensors_t
from robot.estimation.estimator_process import EstimatorProcess
from robot.model import load_robot_description
from robot.model.robot_description import RobotDescription


@pytest.fixture(scope="module")
def description() -> RobotDescription:
    return load_robot_description()


def _sensors(description: RobotDescription, utime: int) -> sim_sensors_t:
    message = sim_sensors_t()
    message.utime, message.tick = utime, utime // 2000
    message.num_joints = len(description.joint_names)
    message.joint_names = list(description.joint_names)
    message.position = [float(v) for v in description.standing_posture]
    message.velocity = [0.0] * message.num_joints
    message.torque = [0.0] * message.num_joints
    message.imu_orientation.w = 1.0
    message.imu_linear_acceleration.z = 9.81
    message.left_ankle_wrench.force.z = -350.0
    message.right_ankle_wrench.force.z = -350.0
    return message


def test_a_sensor_message_comes_out_as_robot_state_with_its_utime(
    description: RobotDescription,
) -> None:
    lc = lcm.LCM("memq://")
    process = EstimatorProcess(lc, description)
    states: list[robot_state_estimate_t] = []
    lc.subscribe(
        channels.ROBOT_STATE,
        lambda _channel, data: states.append(robot_state_estimate_t.decode(data)),
    )
    lc.publish(channels.SIM_SENSORS, _sensors(description, utime=123_456).encode())
    process.handle_pending()
    assert [state.utime for state in states] == [123_456]
    assert states[0].left_foot_in_contact and states[0].right_foot_in_contact
    assert list(states[0].joint_names) == list(description.joint_names)


def test_bad_sensor_messages_are_counted_and_dropped(description: RobotDescription) -> None:
    lc = lcm.LCM("memq://")
    process = EstimatorProcess(lc, description)
    states: list[bytes] = []
    lc.subscribe(channels.ROBOT_STATE, lambda _channel, data: states.append(data))
    lc.publish(channels.SIM_SENSORS, b"not a sim_sensors_t")
    short = _sensors(description, utime=2000)
    short.num_joints, short.joint_names = 2, short.joint_names[:2]
    short.position, short.velocity, short.torque = [0.0] * 2, [0.0] * 2, [0.0] * 2
    lc.publish(channels.SIM_SENSORS, short.encode())
    lc.publish(channels.SIM_SENSORS, _sensors(description, utime=4000).encode())
    process.handle_pending()
    assert process.bad_messages == 2
    assert process.published == 1 and len(states) == 1
    assert "leg joints missing" in process.heartbeat.last_error


def test_stop_ends_run(description: RobotDescription) -> None:
    process = EstimatorProcess(lcm.LCM("memq://"), description)
    process.stop()
    process.run(duration_s=5.0)
    assert process.stopped
