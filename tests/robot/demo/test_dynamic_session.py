"""The dynamic stack in one process: lockstep dispatch, robot time and ground truth."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from behaviors.registry.node_registry import by_json_type
from robot.demo.dynamic_session import DynamicSession
from robot.model.robot_frames import from_state_message


def _idle_tree() -> object:
    return by_json_type("ActionSequenceDefinition").definition_class(name="idle")


@pytest.fixture()
def session() -> DynamicSession:
    return DynamicSession(_idle_tree(), settle_s=0.1)  # type: ignore[arg-type]


def test_every_sim_tick_is_answered_in_the_same_thread(session: DynamicSession) -> None:
    sim = session.sim_process
    assert sim.ticks == 50 and sim.sim.tick == 50
    assert sim.command_timeouts == 0 and sim.stale_commands == 0
    assert sim.commands_applied == 50
    assert session.estimator_process.published == 50
    assert session.controller_process.published == 50
    assert session.diagnostics() == []


def test_robot_time_is_the_robot_state_utime_and_a_step_is_a_thirtieth(
    session: DynamicSession,
) -> None:
    clock = session.host.clock
    assert clock.from_robot_state
    # the newest ROBOT_STATE is of the last tick, stamped before it stepped
    assert session.start_s == pytest.approx(0.098)
    before = session.sim.tick
    for _ in range(30):
        session.step()
    assert session.sim.tick - before == 500  # 16 or 17 sim ticks a behavior tick
    assert session.elapsed_s == pytest.approx(1.0, abs=1e-9)
    assert clock.now_s() == pytest.approx(session.sim.time_s - session.sim.timestep_s)
    assert session.executor is not None and session.succeeded


def test_true_frames_come_from_the_sim_not_the_estimate(session: DynamicSession) -> None:
    estimate_pelvis, _ = from_state_message(session.host.feedback.robot_state)
    true_mid_feet = session.true_frame_pose_in_world("MidFeetZUp")
    assert abs(true_mid_feet.translation[2]) < 0.01  # the soles are on the floor
    sim = session.sim
    sim.data.qpos[0] += 0.5  # only the simulated robot moves: nothing is published
    mujoco.mj_kinematics(sim.model, sim.data)
    moved = session.true_frame_pose_in_world("MidFeetZUp")
    assert moved.translation[0] - true_mid_feet.translation[0] == pytest.approx(0.5, abs=1e-6)
    assert np.allclose(
        from_state_message(session.host.feedback.robot_state)[0].translation,
        estimate_pelvis.translation,
    )


def test_a_negative_settle_time_is_refused() -> None:
    with pytest.raises(ValueError, match="settle time must not be negative, got -1"):
        DynamicSession(_idle_tree(), settle_s=-1.0)  # type: ignore[arg-type]
