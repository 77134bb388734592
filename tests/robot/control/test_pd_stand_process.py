"""bin/pd-stand's LCM edge on memq://: one JOINT_COMMAND per SIM_SENSORS, bad input counted."""

from __future__ import annotations

import lcm

from lcmtypes import channels, joint_command_t
from robot.control.pd_stand import PdStandProcess
from robot.sim import Simulation


def test_each_sensor_message_is_answered_with_a_command_of_its_utime() -> None:
    lc = lcm.LCM("memq://")
    process = PdStandProcess(lc)
    commands: list[joint_command_t] = []
    lc.subscribe(
        channels.JOINT_COMMAND, lambda _, data: commands.append(joint_command_t.decode(data))
    )
    sim = Simulation("flat", 0)
    for utime in (0, 2000, 4000):
        lc.publish(channels.SIM_SENSORS, sim.sensors_message(utime).encode())
        while lc.handle_timeout(0) > 0:
            pass
    assert [c.utime for c in commands] == [0, 2000, 4000]
    assert process.published == 3 and process.bad_messages == 0


def test_garbage_on_the_sensor_channel_is_counted_and_dropped() -> None:
    lc = lcm.LCM("memq://")
    process = PdStandProcess(lc)
    commands: list[bytes] = []
    lc.subscribe(channels.JOINT_COMMAND, lambda _, data: commands.append(data))
    lc.publish(channels.SIM_SENSORS, b"garbage")
    while lc.handle_timeout(0) > 0:
        pass
    assert commands == [] and process.bad_messages == 1
    assert "dropped SIM_SENSORS (too-short)" in process.heartbeat.last_error
