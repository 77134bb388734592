"""Fixtures of the simulator tests: a joint-PD hold of the standing posture."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from lcmtypes import joint_command_t
from robot.sim.simulation import Simulation

# stiff enough for legs and spine to carry the body without sagging backwards (kp 400 lets it fall
# after about 1.5 s), soft for arms, neck and hands
_STIFF_PREFIXES = ("left_hip", "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle")

StandingHold = Callable[[Simulation, int], joint_command_t]


def _standing_hold(sim: Simulation, utime: int = 0) -> joint_command_t:
    posture = dict(zip(sim.description.joint_names, sim.description.standing_posture))
    names = list(sim.actuated_joint_names)
    command = joint_command_t()
    command.utime = utime
    command.num_joints = len(names)
    command.joint_names = names
    command.torque = [0.0] * len(names)
    command.position = [float(posture[name]) for name in names]
    command.velocity = [0.0] * len(names)
    stiff = [name.startswith(_STIFF_PREFIXES + ("spine",)) for name in names]
    command.kp = [1500.0 if s else 30.0 for s in stiff]
    command.kd = [40.0 if s else 1.0 for s in stiff]
    return command


@pytest.fixture
def standing_hold() -> StandingHold:
    """Builds a PD command holding every actuated joint at the standing posture."""
    return _standing_hold
