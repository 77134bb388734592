"""The humanoid's pinocchio model, its sensor sites and the IMU mounting: set up once, here."""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.model.model_errors import RobotModelError
from robot.model.robot_description import RobotDescription

FloatArray = npt.NDArray[np.float64]

IMU_SENSORS = ("imu_orientation", "imu_angular_velocity", "imu_linear_acceleration")
"""The MJCF sensors of the IMU; all three sit on one site."""
_SITE_SENSOR_TAGS = ("framequat", "gyro", "accelerometer", "force", "torque")


@functools.cache
def _built(model_path: Path) -> pin.Model:
    return pin.buildModelFromMJCF(str(model_path))


def load_pinocchio_model(description: RobotDescription) -> pin.Model:
    """A fresh pinocchio model of the description's MJCF: the free flyer, then its joints.

    The joints come in the description's order, so ``q[7:]`` and ``v[6:]`` index like
    ``description.joint_names``. The MJCF is parsed once per process; each call gets its own
    copy to hold data for.

    Raises:
        RobotModelError: pinocchio orders the joints otherwise.
    """
    model = pin.Model(_built(Path(description.model_path)))
    if tuple(model.names[2:]) != tuple(description.joint_names):
        raise RobotModelError(
            f"{Path(description.model_path).name}: pinocchio's joint order differs from the MJCF's"
        )
    return model


def sensor_site(description: RobotDescription, sensor_name: str) -> str:
    """The MJCF site a site sensor (IMU, ankle force and torque) is mounted on.

    Raises:
        RobotModelError: no such sensor on a site in the MJCF.
    """
    return _sensor_sites(Path(description.model_path)).get(sensor_name) or _missing(sensor_name)


@functools.cache
def _sensor_sites(model_path: Path) -> dict[str, str]:
    sites = {}
    for element in ET.parse(model_path).getroot().iter():
        name = element.get("name")
        # framequat names its site in objname, the others in site
        site = element.get("site") or element.get("objname")
        if element.tag in _SITE_SENSOR_TAGS and name and site:
            sites[name] = site
    return sites


def _missing(sensor_name: str) -> str:
    raise RobotModelError(f"sensor {sensor_name!r} on a site is not in the MJCF")


def imu_site(description: RobotDescription) -> str:
    """The IMU's site, once its three sensors are checked to share it.

    Raises:
        RobotModelError: a sensor is missing, or they sit on different sites.
    """
    sites = {sensor: sensor_site(description, sensor) for sensor in IMU_SENSORS}
    site = sites[IMU_SENSORS[0]]
    for sensor, other in sites.items():
        if other != site:
            raise RobotModelError(f"sensor {sensor!r} is not on the IMU site {site!r}")
    return site


def rotation_imu_to_pelvis(description: RobotDescription, model: pin.Model) -> FloatArray:
    """The IMU site's axes in the pelvis frame: how the IMU's orientation becomes the pelvis's."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    pelvis = data.oMf[model.getFrameId(description.frame("Pelvis").mjcf_names[0])]
    imu = data.oMf[model.getFrameId(imu_site(description))]
    return np.array(pelvis.actInv(imu).rotation)
