"""Tests of RobotFrames: forward kinematics into the named robot frames."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from behaviors.frames import ReferenceFrameTree
from lcmtypes import pose3d_t, quaternion_t, robot_state_estimate_t, vector3d_t
from robot.control.wholebody.whole_body_model import WholeBodyModel
from robot.model import load_robot_description
from robot.model.model_errors import UnknownNameError
from robot.model.robot_description import RobotDescription
from robot.model.robot_frames import ROBOT_FRAME_NAMES, RobotFrames, from_state_message


@pytest.fixture(scope="module")
def description() -> RobotDescription:
    return load_robot_description()


@pytest.fixture(scope="module")
def robot_frames(description: RobotDescription) -> RobotFrames:
    return RobotFrames(description)


def _standing_pelvis(description: RobotDescription, yaw_rad: float = 0.0) -> pin.SE3:
    rotation = pin.utils.rpyToMatrix(0.0, 0.0, yaw_rad)
    return pin.SE3(rotation, np.array([1.0, -2.0, description.standing_pelvis_height_m]))


def test_pinocchio_model_has_the_description_joint_order(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    assert tuple(robot_frames.model.names[2:]) == description.joint_names


def test_update_adds_every_robot_frame_under_world(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    tree = ReferenceFrameTree()
    robot_frames.update(tree, _standing_pelvis(description), {})
    for name in ROBOT_FRAME_NAMES:
        assert tree.parent_of(name) == "World"


def test_standing_soles_are_on_the_ground_and_mid_feet_between_them(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    tree = ReferenceFrameTree()
    robot_frames.update(tree, _standing_pelvis(description, yaw_rad=0.7), {})
    left = tree.pose_in_world("LeftSole").translation
    right = tree.pose_in_world("RightSole").translation
    assert left[2] == pytest.approx(0.0, abs=1e-9)
    assert right[2] == pytest.approx(0.0, abs=1e-9)
    mid = tree.pose_in_world("MidFeetZUp")
    np.testing.assert_allclose(mid.translation, 0.5 * (left + right), atol=1e-9)
    np.testing.assert_allclose(mid.rotation, pin.utils.rpyToMatrix(0.0, 0.0, 0.7), atol=1e-9)
    # the left foot is on the left of the mid-feet frame
    assert tree.transform("LeftSole", "MidFeetZUp").translation[1] > 0.05


def test_pelvis_z_up_keeps_only_the_yaw(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    pelvis = pin.SE3(pin.utils.rpyToMatrix(0.2, -0.3, 1.1), np.array([0.5, 0.5, 0.9]))
    tree = ReferenceFrameTree()
    robot_frames.update(tree, pelvis, {})
    z_up = tree.pose_in_world("PelvisZUp")
    np.testing.assert_allclose(z_up.translation, pelvis.translation)
    np.testing.assert_allclose(z_up.rotation[:, 2], [0.0, 0.0, 1.0], atol=1e-12)
    heading = z_up.rotation[:, 0]
    assert np.arctan2(heading[1], heading[0]) == pytest.approx(
        np.arctan2(pelvis.rotation[1, 0], pelvis.rotation[0, 0])
    )


def test_camera_is_above_the_chest_and_forward(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    tree = ReferenceFrameTree()
    robot_frames.update(tree, _standing_pelvis(description), {})
    camera_in_chest = tree.transform("Camera", "Chest").translation
    assert camera_in_chest[2] > 0.3
    assert camera_in_chest[0] > 0.0


def test_update_moves_existing_frames(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    tree = ReferenceFrameTree()
    robot_frames.update(tree, _standing_pelvis(description), {})
    moved = _standing_pelvis(description)
    moved.translation[0] += 0.5
    robot_frames.update(tree, moved, {})
    assert tree.pose_in_world("Pelvis").translation[0] == pytest.approx(1.5)
    assert len(tree) == len(ROBOT_FRAME_NAMES) + 1


def test_neck_yaw_rotates_the_camera_about_the_neck_axis(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    pelvis = _standing_pelvis(description)
    step_rad = 1e-6
    before = robot_frames.poses_in_world(pelvis, robot_frames.joint_array({"neck_yaw": 0.3}))
    after = robot_frames.poses_in_world(
        pelvis, robot_frames.joint_array({"neck_yaw": 0.3 + step_rad})
    )
    velocity = (after["Camera"].translation - before["Camera"].translation) / step_rad
    # the neck yaw axis is the chest's z through the neck joint, which lies below the head
    robot_frames.forward(pelvis, robot_frames.joint_array({"neck_yaw": 0.3}))
    neck = robot_frames.placement("neck_yaw_link")
    axis = neck.rotation[:, 2]
    expected = np.cross(axis, before["Camera"].translation - neck.translation)
    np.testing.assert_allclose(velocity, expected, atol=1e-5)
    rotation_rate = pin.log3(before["Camera"].rotation.T @ after["Camera"].rotation) / step_rad
    np.testing.assert_allclose(before["Camera"].rotation @ rotation_rate, axis, atol=1e-5)


def test_unknown_joint_names_raise_and_leave_the_tree_unchanged(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    tree = ReferenceFrameTree()
    with pytest.raises(UnknownNameError, match="did you mean 'neck_yaw'"):
        robot_frames.update(tree, _standing_pelvis(description), {"nek_yaw": 0.1})
    assert len(tree) == 1


def test_from_state_message_gives_the_pelvis_and_joints() -> None:
    message = robot_state_estimate_t()
    pose = pose3d_t()
    pose.position = vector3d_t()
    pose.position.x, pose.position.y, pose.position.z = 1.0, 2.0, 0.9
    pose.orientation = quaternion_t()
    half = 0.25
    pose.orientation.w, pose.orientation.z = np.cos(half), np.sin(half)
    message.pelvis_pose = pose
    message.num_joints = 2
    message.joint_names = ["neck_yaw", "neck_pitch"]
    message.position = [0.1, -0.2]
    pelvis, joints = from_state_message(message)
    np.testing.assert_allclose(pelvis.translation, [1.0, 2.0, 0.9])
    np.testing.assert_allclose(pelvis.rotation, pin.utils.rpyToMatrix(0.0, 0.0, 0.5), atol=1e-12)
    assert joints == {"neck_yaw": 0.1, "neck_pitch": -0.2}


def test_poses_from_the_controllers_model_match_the_frames_own_kinematics(
    description: RobotDescription, robot_frames: RobotFrames
) -> None:
    pelvis = _standing_pelvis(description, yaw_rad=0.7)
    joints = np.array(description.standing_posture, dtype=float)
    joints += 0.05 * np.random.default_rng(2).standard_normal(len(joints))
    own = robot_frames.poses_in_world(pelvis, joints)
    model = WholeBodyModel(description)
    model.update(robot_frames.configuration(pelvis, joints), np.zeros(model.nv))
    shared = robot_frames.poses_from(model.data)
    assert list(shared) == list(own)
    for name, pose in own.items():
        np.testing.assert_allclose(shared[name].homogeneous, pose.homogeneous, atol=1e-12)
