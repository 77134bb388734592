"""Tests of the robot description: groups, frames, sensors, limits, postures, presets, errors."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from behaviors.frames import UnknownFrameError
from robot.model import RobotModelError, UnknownNameError, load_robot_description
from robot.model.robot_description import ARM_PRESETS_LEFT_RAD, RobotDescription

GROUP_SIZES = {
    "left_leg": 6,
    "right_leg": 6,
    "spine": 3,
    "neck": 2,
    "left_arm": 7,
    "right_arm": 7,
    "left_hand": 6,
    "right_gripper": 2,
}
BEHAVIOR_FRAMES = (
    "Pelvis",
    "PelvisZUp",
    "Chest",
    "Head",
    "Camera",
    "LeftPalm",
    "RightPalm",
    "LeftSole",
    "RightSole",
    "MidFeetZUp",
)


@pytest.fixture(scope="module")
def description() -> RobotDescription:
    return load_robot_description()


def test_joint_groups_have_the_documented_sizes_and_cover_every_joint(
    description: RobotDescription,
) -> None:
    assert {name: len(joints) for name, joints in description.joint_groups.items()} == GROUP_SIZES
    grouped = [j for joints in description.joint_groups.values() for j in joints]
    assert sorted(grouped) == sorted(description.joint_names)


def test_actuators_are_one_per_joint_but_the_coupled_gripper_jaw(
    description: RobotDescription,
) -> None:
    model = mujoco.MjModel.from_xml_path(str(description.model_path))
    assert len(description.actuator_names) == model.nu == sum(GROUP_SIZES.values()) - 1
    unactuated = set(description.joint_names) - set(description.actuator_joint_names)
    assert unactuated == {"right_gripper_right_finger"}
    assert description.effort_limits.shape == (model.nu,)
    assert np.all(description.effort_limits > 0.0)


def test_joint_names_are_systematic(description: RobotDescription) -> None:
    for name in ("left_hip_yaw", "left_knee", "spine_yaw", "neck_pitch", "right_wrist_roll"):
        assert name in description.joint_names
    assert description.joint_group("left_hand")[0] == "left_index"
    assert description.joint_group("right_gripper")[0] == "right_gripper_left_finger"


def test_limits_are_read_only_arrays_in_joint_order(description: RobotDescription) -> None:
    n = len(description.joint_names)
    assert description.position_lower.shape == description.position_upper.shape == (n,)
    assert np.all(description.position_lower < description.position_upper)
    with pytest.raises(ValueError):
        description.position_lower[0] = 0.0
    knee = description.joint_index("left_knee")
    assert description.position_lower[knee] == 0.0


def test_standing_posture_bends_the_knees_within_limits(description: RobotDescription) -> None:
    posture = description.standing_posture
    assert np.all(posture >= description.position_lower)
    assert np.all(posture <= description.position_upper)
    assert posture[description.joint_index("left_knee")] > 0.2
    assert posture[description.joint_index("right_knee")] > 0.2
    assert 0.8 < description.standing_pelvis_height_m < 0.96


def test_every_behavior_frame_is_known(description: RobotDescription) -> None:
    assert set(description.frames) == set(BEHAVIOR_FRAMES)
    assert description.frame("MidFeetZUp").mjcf_names == ("left_sole", "right_sole")
    assert description.frame("PelvisZUp").z_up
    assert not description.frame("Pelvis").z_up


def test_unknown_frame_is_rejected_with_a_suggestion(description: RobotDescription) -> None:
    with pytest.raises(UnknownFrameError, match="did you mean 'LeftPalm'") as caught:
        description.frame("LeftPlam")
    assert "MidFeetZUp" in str(caught.value)


def test_unknown_group_sensor_and_side_are_rejected(description: RobotDescription) -> None:
    with pytest.raises(UnknownNameError, match="did you mean 'left_leg'"):
        description.joint_group("left_lge")
    with pytest.raises(UnknownNameError, match="known: .*imu_orientation"):
        description.sensor("imu_quat_x")
    with pytest.raises(UnknownNameError, match="side"):
        description.hand_type("MIDDLE")


def test_hand_types_per_side(description: RobotDescription) -> None:
    assert description.hand_type("LEFT") == "ABILITY_HAND"
    assert description.hand_type("RIGHT") == "EZ_GRIPPER"


def test_sensors_and_cameras_name_mjcf_objects(description: RobotDescription) -> None:
    model = mujoco.MjModel.from_xml_path(str(description.model_path))
    for name in description.sensor_names:
        assert model.sensor(name).id >= 0
    assert set(description.camera_names) == {"left_color", "right_color", "depth"}
    assert len(description.sole_contact_sites["LEFT"]) == 4


@pytest.mark.parametrize("preset", sorted(ARM_PRESETS_LEFT_RAD))
def test_arm_presets_are_within_limits_and_mirrored(
    description: RobotDescription, preset: str
) -> None:
    for side in ("LEFT", "RIGHT"):
        angles = description.arm_preset(preset, side)
        index = description.joint_indices(f"{side.lower()}_arm")
        assert angles.shape == (7,)
        assert np.all(angles >= description.position_lower[list(index)])
        assert np.all(angles <= description.position_upper[list(index)])
    model = mujoco.MjModel.from_xml_path(str(description.model_path))
    data = mujoco.MjData(model)
    palms = {}
    for side in ("LEFT", "RIGHT"):
        group = description.joint_group(f"{side.lower()}_arm")
        for joint, angle in zip(group, description.arm_preset(preset, side)):
            data.qpos[model.joint(joint).qposadr[0]] = angle
    mujoco.mj_kinematics(model, data)
    for side in ("left", "right"):
        palms[side] = data.xpos[model.body(f"{side}_palm").id].copy()
    # mirrored presets put the palms at mirror images across the sagittal plane
    np.testing.assert_allclose(palms["right"], palms["left"] * [1.0, -1.0, 1.0], atol=1e-9)


def test_wave_holds_the_forearm_up(description: RobotDescription) -> None:
    model = mujoco.MjModel.from_xml_path(str(description.model_path))
    data = mujoco.MjData(model)
    for joint, angle in zip(
        description.joint_group("left_arm"), description.arm_preset("WAVE", "LEFT")
    ):
        data.qpos[model.joint(joint).qposadr[0]] = angle
    mujoco.mj_kinematics(model, data)
    forearm = (
        data.xpos[model.body("left_wrist_yaw_link").id] - data.xpos[model.body("left_forearm").id]
    )
    assert forearm[2] / np.linalg.norm(forearm) > 0.9


def test_unknown_arm_preset_is_rejected(description: RobotDescription) -> None:
    with pytest.raises(UnknownNameError, match="did you mean 'WAVE'"):
        description.arm_preset("WAVES", "LEFT")


def test_a_model_missing_a_described_joint_is_rejected(
    tmp_path: Path, description: RobotDescription
) -> None:
    text = description.model_path.read_text().replace('"neck_pitch"', '"neck_tilt"')
    broken = tmp_path / "humanoid.xml"
    broken.write_text(text)
    with pytest.raises(RobotModelError, match="neck_pitch"):
        load_robot_description(broken)
