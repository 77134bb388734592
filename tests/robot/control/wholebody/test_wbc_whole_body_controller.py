"""The controller's joint acceleration bounds respect the joints' position limits."""

from __future__ import annotations

import numpy as np
import pytest

from robot.control.wholebody.robot_state import RobotState
from robot.control.wholebody.whole_body_controller import WholeBodyController
from robot.model.robot_description import RobotDescription


def _state(description: RobotDescription, joints: np.ndarray, velocities: np.ndarray) -> RobotState:
    q = np.concatenate([[0.0, 0.0, 0.92, 0.0, 0.0, 0.0, 1.0], joints])
    v = np.concatenate([np.zeros(6), velocities])
    return RobotState(0, q, v, {"LEFT": True, "RIGHT": True})


def test_a_joint_racing_at_its_limit_must_brake_and_one_past_it_may_only_return(
    description: RobotDescription,
) -> None:
    controller = WholeBodyController(description)
    joints = np.array(description.standing_posture, dtype=float)
    velocities = np.zeros_like(joints)
    wrist = description.joint_index("left_wrist_pitch")
    elbow = description.joint_index("left_elbow")
    upper = description.position_upper
    lower = description.position_lower
    joints[wrist], velocities[wrist] = upper[wrist] - 0.01, 2.0
    joints[elbow] = lower[elbow] - 0.05
    low, high = controller._acceleration_bounds(_state(description, joints, velocities))
    assert np.all(low <= high)
    horizon_s = controller.parameters.joint_limit_horizon_s
    # it must brake so as to be no further than the limit after the horizon
    assert high[wrist] == pytest.approx(2.0 * (0.01 - 2.0 * horizon_s) / horizon_s**2)
    assert high[wrist] < 0.0
    assert low[elbow] > 0.0  # past the lower limit: only back towards the range
    free = description.joint_index("neck_yaw")
    assert low[free] < -100.0 and high[free] > 100.0


def test_a_tick_after_observe_reuses_the_update_and_counts_it_in_its_timing(
    description: RobotDescription,
) -> None:
    # a clock that moves 1 s per reading: each stage's time says how many readings it spans
    readings = iter(range(1000))
    controller = WholeBodyController(description, clock=lambda: float(next(readings)))
    state = _state(
        description,
        np.array(description.standing_posture, dtype=float),
        np.zeros(len(description.joint_names)),
    )
    updates = []
    update = controller.model.update
    controller.model.update = lambda q, v: (updates.append(q), update(q, v))[1]
    controller.observe(state)
    observed = controller.tick(state)
    assert len(updates) == 1
    assert observed.timing.model_s == 1.0
    assert observed.timing.total_s == observed.timing.model_s + 3.0
    # a state never observed is updated by the tick itself, once
    later = state._replace(utime=2000)
    controller.tick(later)
    assert len(updates) == 2 and updates[-1] is later.q
    # and observing one state then ticking another updates for the one ticked
    controller.observe(state)
    controller.tick(later)
    assert len(updates) == 4 and updates[-1] is later.q
