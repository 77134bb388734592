"""The randomized replication battery: schedules of a robot and operators editing one tree."""

from behaviors.sync.battery.battery_host import BatteryHost
from behaviors.sync.battery.battery_settings import BatterySettings
from behaviors.sync.battery.random_values import random_value
from behaviors.sync.battery.recorded_write import EXECUTION, RecordedWrite
from behaviors.sync.battery.replication_schedule import ReplicationSchedule
from behaviors.sync.battery.schedule_result import ScheduleResult
from behaviors.sync.battery.simulated_network import Publication, SimulatedNetwork

__all__ = [
    "EXECUTION",
    "BatteryHost",
    "BatterySettings",
    "Publication",
    "RecordedWrite",
    "ReplicationSchedule",
    "ScheduleResult",
    "SimulatedNetwork",
    "random_value",
]
