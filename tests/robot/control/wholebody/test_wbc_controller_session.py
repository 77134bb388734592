"""The controller session in closed loop with the in-process sim and estimator."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pinocchio as pin
import pytest

from lcmtypes import (
    channels,
    controller_mode_t,
    dexterous_hand_command_t,
    foot_trajectory_t,
    gripper_command_t,
    hand_pose_trajectory_t,
    neck_trajectory_t,
    se3_waypoint_t,
)
from robot.behavior.motion.trajectory_tracking import hand_pose_message, pose_waypoint
from robot.command_api.lcm_conversions import pose_message
from robot.control.wholebody.controller_errors import QpFailedError
from robot.control.wholebody.controller_session import ControllerSession
from robot.control.wholebody.momentum_qp import QpProblem
from robot.control.wholebody.qp_solvers import QpSolver
from robot.estimation.state_estimator import StateEstimator
from robot.model.robot_description import RobotDescription
from robot.scenario.controller_scenarios import footstep_message, plan_footsteps
from robot.sim.simulation import Simulation


class Loop:
    """Sim, estimator and session in lockstep, one call per control tick."""

    def __init__(self, description: RobotDescription, solver: str = "quadprog") -> None:
        self.sim = Simulation("flat", description=description)
        self.estimator = StateEstimator(description)
        self.session = ControllerSession(description, solver=solver)
        self.state = None
        self.task_status = None

    def run(self, duration_s: float) -> Iterator[None]:
        for _ in range(int(round(duration_s / self.sim.timestep_s))):
            self.state = self.estimator.update(self.sim.sensors_message())
            self.output = self.session.tick(self.state)
            self.task_status = self.output.task_status or self.task_status
            self.sim.apply(self.output.joint_command)
            self.sim.step()
            yield

    def advance(self, duration_s: float) -> None:
        for _ in self.run(duration_s):
            pass

    def truth_pelvis_height_m(self) -> float:
        return float(self.sim.data.body("pelvis").xpos[2])


@pytest.fixture()
def loop(description: RobotDescription) -> Loop:
    return Loop(description)


def _hand_pose(
    loop: Loop, target: pin.SE3, frame_name: str = "world", orientation_weight: float = -1.0
) -> hand_pose_trajectory_t:
    message = hand_pose_message("LEFT", [pose_waypoint(1.0, target)])
    message.command_id = 11
    message.frame_name = frame_name
    weights = message.orientation_weights
    weights.x = weights.y = weights.z = orientation_weight
    return message


@pytest.mark.slow
def test_it_stands_balanced_and_reports_status(loop: Loop) -> None:
    loop.advance(2.0)
    status = loop.output.status
    assert status.mode == controller_mode_t.WALKING and status.qp_ok
    assert status.qp_solver == "quadprog"
    assert loop.truth_pelvis_height_m() == pytest.approx(0.924, abs=0.01)
    icp = np.array([status.capture_point_actual.x, status.capture_point_actual.y])
    desired = np.array([status.capture_point_desired.x, status.capture_point_desired.y])
    assert np.linalg.norm(icp - desired) < 0.005
    names = [task.task_name for task in loop.task_status.tasks]
    assert "footsteps" in names and "left_arm" in names
    assert len(loop.output.joint_command.joint_names) == 38


@pytest.mark.slow
def test_a_hand_pose_is_reached_in_task_space_while_balancing(loop: Loop) -> None:
    loop.advance(0.1)
    palm = loop.session._poses["LeftPalm"]
    target = pin.SE3(palm.rotation, palm.translation + np.array([0.1, 0.0, 0.1]))
    assert loop.session.command(
        channels.CONTROLLER_HAND_POSE_TRAJECTORY, _hand_pose(loop, target)
    ).accepted
    loop.advance(2.5)
    truth = loop.sim.data.body("left_palm")
    assert np.linalg.norm(truth.xpos - target.translation) < 0.02
    rotation = truth.xmat.reshape(3, 3)
    assert math.degrees(np.linalg.norm(pin.log3(rotation.T @ target.rotation))) < 3.0
    tracking = {t.task_name: t for t in loop.task_status.tasks}["left_arm"]
    assert tracking.command_id == 11 and tracking.linear_error < 0.02


@pytest.mark.slow
def test_zero_orientation_weights_leave_the_palm_orientation_free(loop: Loop) -> None:
    loop.advance(0.1)
    palm = loop.session._poses["LeftPalm"]
    # an orientation the wrist cannot take: free, it must not pull the position off
    turned = palm.rotation @ pin.utils.rpyToMatrix(0.0, 2.5, 0.0)
    target = pin.SE3(turned, palm.translation + np.array([0.1, 0.0, 0.1]))
    message = _hand_pose(loop, target, orientation_weight=0.0)
    assert loop.session.command(channels.CONTROLLER_HAND_POSE_TRAJECTORY, message).accepted
    loop.advance(2.5)
    truth = loop.sim.data.body("left_palm")
    assert np.linalg.norm(truth.xpos - target.translation) < 0.01
    rotation = truth.xmat.reshape(3, 3)
    assert math.degrees(np.linalg.norm(pin.log3(rotation.T @ turned))) > 30.0


@pytest.mark.slow
def test_nan_and_unknown_frames_are_refused_and_the_rest_keeps_working(loop: Loop) -> None:
    loop.advance(0.1)
    palm = loop.session._poses["LeftPalm"]
    bad = _hand_pose(loop, palm)
    bad.waypoints[0].pose.position.x = math.nan
    outcome = loop.session.command(channels.CONTROLLER_HAND_POSE_TRAJECTORY, bad)
    assert not outcome.accepted and "finite" in outcome.reason
    unknown = _hand_pose(loop, palm, frame_name="door_pnael")
    outcome = loop.session.command(channels.CONTROLLER_HAND_POSE_TRAJECTORY, unknown)
    assert not outcome.accepted
    assert "unknown trajectory frame 'door_pnael'; known: world, Pelvis" in outcome.reason
    neck = neck_trajectory_t()
    neck.command_id, neck.num_waypoints = 12, 1
    neck.time_s, neck.yaw, neck.pitch = [0.5], [0.4], [0.2]
    assert loop.session.command(channels.CONTROLLER_NECK_TRAJECTORY, neck).accepted
    loop.advance(1.5)
    status = loop.output.status
    assert status.mode == controller_mode_t.WALKING
    assert status.commands_rejected == 2 and "door_pnael" in status.last_rejection
    joints = dict(zip(loop.state.joint_names, loop.state.position))
    assert joints["neck_yaw"] == pytest.approx(0.4, abs=0.03)


def test_a_stale_state_puts_it_in_damping_with_the_reason(loop: Loop) -> None:
    loop.advance(0.2)
    late = loop.estimator.update(loop.sim.sensors_message())
    late.utime += 200_000
    output = loop.session.tick(late)
    assert output.status.mode == controller_mode_t.DAMPING
    assert output.status.mode_reason.startswith("stale state: 202 ms")
    assert max(output.joint_command.kd) > 0.0 and not any(output.joint_command.torque)
    refused = loop.session.command(channels.CONTROLLER_NECK_TRAJECTORY, neck_trajectory_t())
    assert not refused.accepted and "request WALKING first" in refused.reason


class _FailingSolver(QpSolver):
    name = "failing"

    def solve(self, problem: QpProblem) -> np.ndarray:
        raise QpFailedError("no solution (scripted)")


@pytest.mark.slow
def test_a_failed_qp_damps_and_walking_can_be_requested_again(loop: Loop) -> None:
    loop.advance(0.2)
    working = loop.session.controller.solver
    loop.session.controller.solver = _FailingSolver()
    loop.advance(0.01)
    assert loop.output.status.mode == controller_mode_t.DAMPING
    assert "QP failed: no solution (scripted)" in loop.output.status.mode_reason
    loop.session.controller.solver = working
    request = controller_mode_t()
    request.mode, request.reason = controller_mode_t.WALKING, "test"
    assert loop.session.command(channels.CONTROLLER_MODE, request).accepted
    loop.advance(1.0)
    assert loop.output.status.mode == controller_mode_t.WALKING
    assert loop.truth_pelvis_height_m() > 0.85


@pytest.mark.slow
def test_a_shove_beyond_recovery_ends_in_damping_with_the_fall(loop: Loop) -> None:
    loop.advance(0.5)
    loop.sim.push("pelvis", np.array([0.0, 900.0, 0.0]), 0.2)
    for _ in loop.run(3.0):
        if loop.output.status.mode == controller_mode_t.DAMPING:
            break
    assert loop.output.status.mode == controller_mode_t.DAMPING
    assert loop.output.status.mode_reason.startswith("fall: ")


@pytest.mark.slow
@pytest.mark.parametrize("solver", ["quadprog", "osqp"])
def test_it_walks_four_steps_to_the_commanded_stance(
    description: RobotDescription, solver: str
) -> None:
    loop = Loop(description, solver)
    loop.advance(0.5)
    planned = plan_footsteps(loop.state, 4, 0.25, 0.0, 0.0, "LEFT")
    message = footstep_message(planned, 0.7, 0.25)
    assert loop.session.command(channels.CONTROLLER_FOOTSTEPS, message).accepted
    loop.advance(6.0)
    assert loop.output.status.mode == controller_mode_t.WALKING
    for side, target in dict(planned).items():
        truth = loop.sim.data.site(f"{side.lower()}_sole").xpos
        assert np.linalg.norm(truth[:2] - target.translation[:2]) < 0.03


@pytest.mark.slow
def test_a_single_foot_lifts_after_the_weight_shift_and_lands_again(loop: Loop) -> None:
    loop.advance(0.2)
    sole = loop.session._poses["LeftSole"]
    message = foot_trajectory_t()
    message.command_id, message.side, message.frame_name = 21, foot_trajectory_t.LEFT, "world"
    message.execution_mode = foot_trajectory_t.OVERRIDE
    up, down = se3_waypoint_t(), se3_waypoint_t()
    up.time_s, down.time_s = 1.0, 2.5
    up.pose = pose_message(pin.SE3(sole.rotation, sole.translation + np.array([0.05, 0, 0.1])))
    down.pose = pose_message(sole)
    message.waypoints, message.num_waypoints, message.load_at_end = [up, down], 2, True
    assert loop.session.command(channels.CONTROLLER_FOOT_TRAJECTORY, message).accepted
    heights = []
    for _ in loop.run(4.5):
        heights.append(float(loop.sim.data.site("left_sole").xpos[2]))
    assert max(heights[:400]) < 0.005  # the first second only moves the weight
    assert max(heights) == pytest.approx(0.1, abs=0.01)
    assert heights[-1] < 0.005 and loop.session.commands.lifted is None
    assert loop.output.status.mode == controller_mode_t.WALKING


def test_hand_and_gripper_reach_their_targets_within_the_force_limit(loop: Loop) -> None:
    loop.advance(0.1)
    hand = dexterous_hand_command_t()
    hand.command_id, hand.side, hand.mode = 22, 0, dexterous_hand_command_t.MODE_POSITION
    hand.positions, hand.velocities = [1.0] * 6, [0.0] * 6
    gripper = gripper_command_t()
    gripper.command_id, gripper.side, gripper.aperture, gripper.force_limit = 23, 1, 0.06, 20.0
    assert loop.session.command(channels.CONTROLLER_HAND_COMMAND, hand).accepted
    assert loop.session.command(channels.CONTROLLER_GRIPPER_COMMAND, gripper).accepted
    wrong_side = gripper_command_t()
    wrong_side.side = 0
    refused = loop.session.command(channels.CONTROLLER_GRIPPER_COMMAND, wrong_side)
    assert "the LEFT side carries ABILITY_HAND, not a gripper" in refused.reason
    loop.advance(1.5)
    joints = dict(zip(loop.state.joint_names, loop.state.position))
    assert joints["left_index"] == pytest.approx(1.0, abs=0.05)
    assert joints["right_gripper_left_finger"] == pytest.approx(0.02, abs=0.003)
    torques = dict(zip(loop.output.joint_command.joint_names, loop.output.joint_command.torque))
    assert abs(torques["right_gripper_left_finger"]) <= 20.0


def test_a_gripper_commanded_shut_presses_at_its_force_limit(loop: Loop) -> None:
    # what it holds (a 24 mm lever) stops the slides millimetres short of shut: the grip must not
    # depend on how far short, so shut means pressing at the limit
    loop.advance(0.1)
    gripper = gripper_command_t()
    gripper.command_id, gripper.side, gripper.aperture, gripper.force_limit = 24, 1, 0.0, 30.0
    assert loop.session.command(channels.CONTROLLER_GRIPPER_COMMAND, gripper).accepted
    loop.advance(1.5)
    torques = dict(zip(loop.output.joint_command.joint_names, loop.output.joint_command.torque))
    assert torques["right_gripper_left_finger"] == pytest.approx(-30.0)  # the driven slide


def test_a_gripper_never_commanded_rests_shut_without_squeezing(loop: Loop) -> None:
    loop.advance(0.5)
    torques = dict(zip(loop.output.joint_command.joint_names, loop.output.joint_command.torque))
    joints = dict(zip(loop.state.joint_names, loop.state.position))
    assert abs(torques["right_gripper_left_finger"]) < 1.0
    assert joints["right_gripper_left_finger"] == pytest.approx(0.0, abs=1e-3)


def test_leaving_walking_mode_drops_the_walk_so_walking_again_starts_standing(
    loop: Loop,
) -> None:
    loop.advance(0.2)
    planned = plan_footsteps(loop.state, 2, 0.2, 0.0, 0.0, "LEFT")
    assert loop.session.command(
        channels.CONTROLLER_FOOTSTEPS, footstep_message(planned, 0.7, 0.25)
    ).accepted
    loop.advance(0.6)  # past the first transfer, into the swing
    assert loop.session.controller.walking.swing_footstep is not None
    request = controller_mode_t()
    request.mode = controller_mode_t.DAMPING
    assert loop.session.command(channels.CONTROLLER_MODE, request).accepted
    walking = loop.session.controller.walking
    assert not walking.walking and walking.swing_footstep is None
    assert loop.session.mode_reason == "requested"


def test_answer_then_report_gives_the_messages_of_tick(description: RobotDescription) -> None:
    loop = Loop(description)
    split = ControllerSession(description)
    for _ in loop.run(0.05):
        command = split.answer(loop.state)
        status, task, events = split.report()
        output = loop.output
        assert command.utime == output.joint_command.utime
        assert command.torque == output.joint_command.torque
        for message in (status, output.status):  # compute times (and overruns) differ by run
            message.qp_setup_time_s = message.qp_solve_time_s = message.tick_compute_time_s = 0.0
            message.ticks_overrun = 0
        assert status.encode() == output.status.encode()
        assert (task is None) == (output.task_status is None)
        if task is not None:
            assert task.encode() == output.task_status.encode()
        assert [e.encode() for e in events] == [e.encode() for e in output.footstep_events]
