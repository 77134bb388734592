"""Process-edge tests of the kinematic robot's LCM adapter on memq://."""

from __future__ import annotations

import lcm
import pytest

from lcmtypes import (
    channels,
    controller_status_t,
    heartbeat_t,
    neck_trajectory_t,
    robot_state_estimate_t,
    task_status_t,
)
from robot.kinematic.kinematic_robot_process import KinematicRobotProcess
from robot.model import load_robot_description


class _Inbox:
    def __init__(self, lc: lcm.LCM, channel: str) -> None:
        self.messages: list[bytes] = []
        lc.subscribe(channel, lambda _channel, data: self.messages.append(data))


def _neck_command(command_id: int, yaw_rad: float) -> neck_trajectory_t:
    message = neck_trajectory_t()
    message.command_id, message.execution_mode = command_id, neck_trajectory_t.OVERRIDE
    message.num_waypoints = 1
    message.time_s, message.yaw, message.pitch = [0.2], [yaw_rad], [0.0]
    return message


@pytest.fixture
def lc() -> lcm.LCM:
    return lcm.LCM("memq://")


def test_a_neck_command_on_lcm_moves_the_neck_in_robot_state(lc: lcm.LCM) -> None:
    process = KinematicRobotProcess(lc, load_robot_description(), rate_hz=100.0)
    states = _Inbox(lc, channels.ROBOT_STATE)
    statuses = _Inbox(lc, channels.CONTROLLER_STATUS)
    tasks = _Inbox(lc, channels.TASK_STATUS)
    lc.publish(channels.CONTROLLER_NECK_TRAJECTORY, _neck_command(3, 0.4).encode())
    process.handle_pending()
    for _ in range(30):
        process.tick()
        process.handle_pending()
    state = robot_state_estimate_t.decode(states.messages[-1])
    assert state.utime == 300_000  # robot time starts at 0 and advances with the ticks
    assert state.position[list(state.joint_names).index("neck_yaw")] == pytest.approx(0.4)
    assert controller_status_t.decode(statuses.messages[-1]).qp_solver == "kinematic"
    neck = next(t for t in task_status_t.decode(tasks.messages[-1]).tasks if t.task_name == "neck")
    assert neck.command_id == 3 and neck.progress == 1.0
    assert len(states.messages) == len(tasks.messages) == 30


def test_undecodable_messages_are_counted_and_dropped(lc: lcm.LCM) -> None:
    process = KinematicRobotProcess(lc, load_robot_description())
    lc.publish(channels.CONTROLLER_NECK_TRAJECTORY, b"garbage")
    lc.publish(channels.CONTROLLER_ARM_TRAJECTORY, _neck_command(4, 0.1).encode())
    process.handle_pending()
    process.tick()
    assert process.decode_errors == 2
    assert process.robot.rejected_count == 0


def test_run_publishes_a_kinematic_robot_heartbeat(lc: lcm.LCM) -> None:
    process = KinematicRobotProcess(lc, load_robot_description(), rate_hz=50.0)
    heartbeats = _Inbox(lc, channels.HEARTBEAT)
    process.run(duration_s=0.7)
    process.handle_pending()
    assert process.ticks >= 20
    names = {heartbeat_t.decode(data).process_name for data in heartbeats.messages}
    assert names == {"kinematic-robot"}
