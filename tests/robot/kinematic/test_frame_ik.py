"""Damped least-squares IK of one frame: reachable targets are met, unreachable ones end closest."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot.kinematic.frame_ik import ORIENTATION, POSE, POSITION, solve_frame_ik
from robot.model import load_robot_description
from robot.model.robot_frames import RobotFrames

DESCRIPTION = load_robot_description()
FRAMES = RobotFrames(DESCRIPTION)
PELVIS = pin.SE3(np.eye(3), np.array([0.0, 0.0, DESCRIPTION.standing_pelvis_height_m]))
STANDING = np.array(DESCRIPTION.standing_posture, dtype=float)
ARM = DESCRIPTION.joint_indices("left_arm")
LOWER, UPPER = DESCRIPTION.position_lower, DESCRIPTION.position_upper


def _palm(joints: np.ndarray) -> pin.SE3:
    FRAMES.forward(PELVIS, joints)
    return FRAMES.placement("left_palm")


@settings(max_examples=15, deadline=None)
@given(
    st.lists(st.floats(min_value=0.2, max_value=0.8), min_size=7, max_size=7),
    st.lists(st.floats(min_value=-0.2, max_value=0.2), min_size=7, max_size=7),
)
def test_a_reachable_pose_near_the_start_is_reached(
    fractions: list[float], offsets_rad: list[float]
) -> None:
    # a local solver: a target the arm can take (forward kinematics of a posture within the
    # limits) is reached from a start within 0.2 rad of it, as when tracking step by step
    indices = list(ARM)
    goal_joints = STANDING.copy()
    goal_joints[indices] = LOWER[indices] + np.array(fractions) * (UPPER[indices] - LOWER[indices])
    start = goal_joints.copy()
    start[indices] = np.clip(start[indices] + np.array(offsets_rad), LOWER[indices], UPPER[indices])
    target = _palm(goal_joints)
    result = solve_frame_ik(FRAMES, PELVIS, start, "left_palm", ARM, target, max_iterations=300)
    assert result.position_error_m < 1e-3 and result.angular_error_rad < 1e-2


def test_only_the_named_joints_move_and_they_stay_within_their_limits() -> None:
    far = pin.SE3(np.eye(3), np.array([2.0, 1.0, 2.0]))
    result = solve_frame_ik(FRAMES, PELVIS, STANDING, "left_palm", ARM, far, task=POSITION)
    others = [i for i in range(len(STANDING)) if i not in ARM]
    np.testing.assert_array_equal(result.joint_positions[others], STANDING[others])
    assert np.all(result.joint_positions >= LOWER - 1e-12)
    assert np.all(result.joint_positions <= UPPER + 1e-12)


def test_an_unreachable_target_ends_closer_than_it_started() -> None:
    far = pin.SE3(np.eye(3), np.array([1.5, 0.5, 1.2]))
    before_m = np.linalg.norm(_palm(STANDING).translation - far.translation)
    result = solve_frame_ik(FRAMES, PELVIS, STANDING, "left_palm", ARM, far, task=POSITION)
    assert 0.3 < result.position_error_m < before_m
    assert np.isfinite(result.joint_positions).all()


def test_position_only_leaves_the_orientation_free_and_orientation_only_the_position() -> None:
    start = _palm(STANDING)
    moved = pin.SE3(np.eye(3), start.translation + np.array([0.1, 0.0, 0.1]))
    position = solve_frame_ik(FRAMES, PELVIS, STANDING, "left_palm", ARM, moved, task=POSITION)
    assert position.position_error_m < 1e-3
    turned = pin.SE3(start.rotation @ pin.utils.rpyToMatrix(0.3, 0.0, 0.0), np.zeros(3))
    orientation = solve_frame_ik(
        FRAMES, PELVIS, STANDING, "left_palm", ARM, turned, task=ORIENTATION
    )
    assert orientation.angular_error_rad < 1e-3
    assert orientation.position_error_m > 0.5  # the origin was never asked for


def test_a_control_frame_is_what_reaches_the_target() -> None:
    control = pin.SE3(np.eye(3), np.array([0.0, 0.0, -0.1]))
    target = _palm(STANDING) * control
    target = pin.SE3(target.rotation, target.translation + np.array([0.05, 0.0, 0.05]))
    result = solve_frame_ik(
        FRAMES, PELVIS, STANDING, "left_palm", ARM, target, control_frame=control, task=POSE
    )
    assert (_palm(result.joint_positions) * control).isApprox(target, 1e-2)
    assert result.position_error_m < 1e-3


def test_the_start_is_not_modified() -> None:
    start = STANDING.copy()
    solve_frame_ik(FRAMES, PELVIS, start, "left_palm", ARM, pin.SE3.Identity(), max_iterations=3)
    np.testing.assert_array_equal(start, STANDING)
    assert pytest.approx(start) == STANDING
