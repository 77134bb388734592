"""The one pinocchio model setup: joint order, sensor sites, the IMU's mounting."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from robot.model import RobotModelError, load_robot_description
from robot.model.pinocchio_model import (
    IMU_SENSORS,
    imu_site,
    load_pinocchio_model,
    rotation_imu_to_pelvis,
    sensor_site,
)

DESCRIPTION = load_robot_description()


def test_the_joints_follow_the_free_flyer_in_description_order() -> None:
    model = load_pinocchio_model(DESCRIPTION)
    assert tuple(model.names[2:]) == DESCRIPTION.joint_names
    assert model.nq == 7 + len(DESCRIPTION.joint_names)


def test_each_load_is_its_own_copy() -> None:
    first, second = load_pinocchio_model(DESCRIPTION), load_pinocchio_model(DESCRIPTION)
    first.lowerPositionLimit[7] = -123.0
    assert second.lowerPositionLimit[7] != -123.0


def test_a_description_in_another_joint_order_is_refused() -> None:
    shuffled = dataclasses.replace(DESCRIPTION, joint_names=DESCRIPTION.joint_names[::-1])
    with pytest.raises(RobotModelError, match="joint order differs"):
        load_pinocchio_model(shuffled)


def test_the_imu_sensors_share_one_site_and_an_unknown_sensor_is_named() -> None:
    site = imu_site(DESCRIPTION)
    assert {sensor_site(DESCRIPTION, sensor) for sensor in IMU_SENSORS} == {site}
    with pytest.raises(RobotModelError, match="'no_such_sensor'"):
        sensor_site(DESCRIPTION, "no_such_sensor")


def test_the_imu_mounting_is_a_rotation() -> None:
    rotation = rotation_imu_to_pelvis(DESCRIPTION, load_pinocchio_model(DESCRIPTION))
    np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(rotation) == pytest.approx(1.0)
