"""The one place that names the humanoid's joints, frames, sensors, hands and postures."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import NamedTuple

import mujoco
import numpy as np
import numpy.typing as npt

from behaviors.frames.frame_errors import UnknownFrameError
from robot.model.model_errors import RobotModelError, UnknownNameError

HUMANOID_MJCF_PATH = Path(__file__).resolve().with_name("humanoid.xml")

SIDES = ("LEFT", "RIGHT")

_LEG = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")
_ARM = (
    "shoulder_pitch",
    "shoulder_roll",
    "shoulder_yaw",
    "elbow",
    "wrist_yaw",
    "wrist_pitch",
    "wrist_roll",
)
# the order of the ability hand node's joint targets
_HAND = ("index", "middle", "ring", "pinky", "thumb_flexor", "thumb_rotator")

JOINT_GROUPS: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {
        "left_leg": tuple(f"left_{j}" for j in _LEG),
        "right_leg": tuple(f"right_{j}" for j in _LEG),
        "spine": ("spine_yaw", "spine_pitch", "spine_roll"),
        "neck": ("neck_yaw", "neck_pitch"),
        "left_arm": tuple(f"left_{j}" for j in _ARM),
        "right_arm": tuple(f"right_{j}" for j in _ARM),
        "left_hand": tuple(f"left_{j}" for j in _HAND),
        "right_gripper": ("right_gripper_left_finger", "right_gripper_right_finger"),
    }
)

HAND_TYPES: Mapping[str, str] = MappingProxyType({"LEFT": "ABILITY_HAND", "RIGHT": "EZ_GRIPPER"})


class FrameSpec(NamedTuple):
    """How a stack frame is found in the MJCF.

    Attributes:
        mjcf_type: ``body``, ``site``, or ``site_midpoint`` (the mean of the named sites).
        mjcf_names: the MJCF objects it is built from.
        z_up: keep only the yaw of the orientation, so z is the world's up axis.
    """

    mjcf_type: str
    mjcf_names: tuple[str, ...]
    z_up: bool = False


FRAMES: Mapping[str, FrameSpec] = MappingProxyType(
    {
        "Pelvis": FrameSpec("body", ("pelvis",)),
        "PelvisZUp": FrameSpec("body", ("pelvis",), z_up=True),
        "Chest": FrameSpec("body", ("chest",)),
        "Head": FrameSpec("body", ("head",)),
        # x forward, z up at the depth camera; MuJoCo's camera itself looks along its -z
        "Camera": FrameSpec("site", ("head_camera",)),
        "LeftPalm": FrameSpec("body", ("left_palm",)),
        "RightPalm": FrameSpec("body", ("right_palm",)),
        "LeftSole": FrameSpec("site", ("left_sole",)),
        "RightSole": FrameSpec("site", ("right_sole",)),
        # yaw is the mean of the two soles' yaws when the sim or estimator builds it
        "MidFeetZUp": FrameSpec("site_midpoint", ("left_sole", "right_sole"), z_up=True),
    }
)

SENSORS: tuple[str, ...] = (
    "imu_orientation",
    "imu_angular_velocity",
    "imu_linear_acceleration",
    "left_ankle_force",
    "left_ankle_torque",
    "right_ankle_force",
    "right_ankle_torque",
    "left_wrist_force",
    "left_wrist_torque",
    "right_wrist_force",
    "right_wrist_torque",
)

CAMERAS: Mapping[str, str] = MappingProxyType(
    {"left_color": "head_left_color", "right_color": "head_right_color", "depth": "head_depth"}
)

SOLE_CORNERS = ("front_left", "front_right", "back_left", "back_right")

# knees bent a little so the legs are away from the singularity; the pelvis is lower accordingly
STANDING_POSTURE_RAD: Mapping[str, float] = MappingProxyType(
    {
        "left_hip_pitch": -0.3,
        "left_knee": 0.6,
        "left_ankle_pitch": -0.3,
        "right_hip_pitch": -0.3,
        "right_knee": 0.6,
        "right_ankle_pitch": -0.3,
        "left_shoulder_roll": 0.15,
        "left_elbow": 0.3,
        "right_shoulder_roll": -0.15,
        "right_elbow": 0.3,
    }
)

# left arm, shoulder to wrist [rad]; the right arm mirrors them (see ``arm_preset``)
ARM_PRESETS_LEFT_RAD: Mapping[str, tuple[float, ...]] = MappingProxyType(
    {
        "HOME": (0.0, 0.15, 0.0, 0.3, 0.0, 0.0, 0.0),
        "READY": (-0.3, 0.25, 0.0, 1.4, 0.0, 0.0, 0.0),
        "TUCKED": (0.2, 0.1, 0.0, 2.3, 0.0, 0.0, 0.0),
        "ARMS_UP": (-2.9, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0),
        "WAVE": (0.0, 1.45, 1.5708, 1.5, 0.0, 0.0, 0.0),
    }
)

# roll and yaw axes are the same vectors on both sides, so mirroring negates them
_ARM_MIRROR_SIGNS = np.array([1.0, -1.0, -1.0, 1.0, -1.0, 1.0, -1.0])

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class RobotDescription:
    """Names, limits and postures of the humanoid, checked against its MJCF.

    Arrays are read-only; per-joint arrays follow ``joint_names`` (the MJCF order, which is also
    pinocchio's order after the free joint), per-actuator arrays follow ``actuator_names``.

    Attributes:
        model_path: the MJCF file.
        floating_base_joint: the free joint of the pelvis.
        joint_names: every joint but the free joint, in MJCF order.
        joint_groups: group name to ordered joint names.
        position_lower: lower joint limits [rad, m for the gripper slides].
        position_upper: upper joint limits [rad, m for the gripper slides].
        actuator_names: the motors in MJCF order.
        actuator_joint_names: the joint each motor drives.
        effort_limits: motor force limits [Nm, N for the gripper].
        frames: stack frame name to how it is found in the MJCF.
        sensor_names: the MJCF sensors the sim publishes.
        camera_names: role (left_color, right_color, depth) to MJCF camera.
        sole_contact_sites: side to the four sole-corner site names.
        hand_types: side to hand type (ABILITY_HAND, EZ_GRIPPER).
        standing_posture: joint angles of the nominal stance, per joint [rad].
        standing_pelvis_height_m: pelvis height above flat ground in that stance [m].
        total_mass_kg: the mass of the whole robot [kg].
    """

    model_path: Path
    floating_base_joint: str
    joint_names: tuple[str, ...]
    joint_groups: Mapping[str, tuple[str, ...]]
    position_lower: FloatArray
    position_upper: FloatArray
    actuator_names: tuple[str, ...]
    actuator_joint_names: tuple[str, ...]
    effort_limits: FloatArray
    frames: Mapping[str, FrameSpec]
    sensor_names: tuple[str, ...]
    camera_names: Mapping[str, str]
    sole_contact_sites: Mapping[str, tuple[str, ...]]
    hand_types: Mapping[str, str]
    standing_posture: FloatArray
    standing_pelvis_height_m: float
    total_mass_kg: float

    def frame(self, name: str) -> FrameSpec:
        """The MJCF source of a stack frame; raises UnknownFrameError with suggestions."""
        if name not in self.frames:
            raise UnknownFrameError(name, self.frames, context="robot description")
        return self.frames[name]

    def joint_group(self, name: str) -> tuple[str, ...]:
        """The ordered joint names of a group."""
        if name not in self.joint_groups:
            raise UnknownNameError("joint group", name, self.joint_groups)
        return self.joint_groups[name]

    def joint_index(self, name: str) -> int:
        """The index of a joint in ``joint_names`` and the per-joint arrays."""
        if name not in self.joint_names:
            raise UnknownNameError("joint", name, self.joint_names)
        return self.joint_names.index(name)

    def joint_indices(self, group: str) -> tuple[int, ...]:
        """The indices of a group's joints in ``joint_names``."""
        return tuple(self.joint_index(j) for j in self.joint_group(group))

    def sensor(self, name: str) -> str:
        """Checks a sensor name and returns it."""
        if name not in self.sensor_names:
            raise UnknownNameError("sensor", name, self.sensor_names)
        return name

    def hand_type(self, side: str) -> str:
        """The hand type on a side (LEFT or RIGHT)."""
        if side not in self.hand_types:
            raise UnknownNameError("side", side, self.hand_types)
        return self.hand_types[side]

    def arm_preset(self, preset: str, side: str) -> FloatArray:
        """The seven arm joint angles of a preset, shoulder to wrist, mirrored for RIGHT [rad]."""
        if preset not in ARM_PRESETS_LEFT_RAD:
            raise UnknownNameError("arm preset", preset, ARM_PRESETS_LEFT_RAD)
        if side not in SIDES:
            raise UnknownNameError("side", side, SIDES)
        angles = np.array(ARM_PRESETS_LEFT_RAD[preset])
        return angles if side == "LEFT" else angles * _ARM_MIRROR_SIGNS


def _read_only(values: list[float]) -> FloatArray:
    array = np.array(values, dtype=float)
    array.flags.writeable = False
    return array


def _check_names(
    model: mujoco.MjModel, obj: mujoco.mjtObj, names: tuple[str, ...], what: str
) -> None:
    for name in names:
        if mujoco.mj_name2id(model, obj, name) < 0:
            raise RobotModelError(f"{what} {name!r} is not in the MJCF")


def load_robot_description(path: str | Path = HUMANOID_MJCF_PATH) -> RobotDescription:
    """Loads the MJCF and checks every name the description uses against it.

    Args:
        path: the humanoid MJCF file.

    Returns:
        The description.

    Raises:
        RobotModelError: the MJCF lacks a named object, has joints in no group, or a joint
            without a range.
    """
    model_path = Path(path).resolve()
    model = mujoco.MjModel.from_xml_path(str(model_path))
    free = [i for i in range(model.njnt) if model.jnt_type[i] == mujoco.mjtJoint.mjJNT_FREE]
    if len(free) != 1:
        raise RobotModelError(f"{model_path.name}: expected one free joint, found {len(free)}")
    joint_ids = [i for i in range(model.njnt) if i != free[0]]
    joint_names = tuple(model.joint(i).name for i in joint_ids)
    grouped = [j for group in JOINT_GROUPS.values() for j in group]
    _check_names(model, mujoco.mjtObj.mjOBJ_JOINT, tuple(grouped), "joint")
    ungrouped = sorted(set(joint_names) - set(grouped))
    if ungrouped:
        raise RobotModelError(f"joints in no group: {', '.join(ungrouped)}")
    unlimited = [model.joint(i).name for i in joint_ids if not model.jnt_limited[i]]
    if unlimited:
        raise RobotModelError(f"joints without a range: {', '.join(unlimited)}")

    for spec in FRAMES.values():
        obj = mujoco.mjtObj.mjOBJ_BODY if spec.mjcf_type == "body" else mujoco.mjtObj.mjOBJ_SITE
        _check_names(model, obj, spec.mjcf_names, "frame source")
    _check_names(model, mujoco.mjtObj.mjOBJ_SENSOR, SENSORS, "sensor")
    _check_names(model, mujoco.mjtObj.mjOBJ_CAMERA, tuple(CAMERAS.values()), "camera")
    sole_sites = {
        side: tuple(f"{side.lower()}_sole_{corner}_site" for corner in SOLE_CORNERS)
        for side in SIDES
    }
    for sites in sole_sites.values():
        _check_names(model, mujoco.mjtObj.mjOBJ_SITE, sites, "sole contact site")
    for name in STANDING_POSTURE_RAD:
        if name not in joint_names:
            raise UnknownNameError("joint of the standing posture", name, joint_names)

    actuator_names = tuple(model.actuator(i).name for i in range(model.nu))
    actuator_joints = tuple(model.joint(model.actuator_trnid[i, 0]).name for i in range(model.nu))
    unbounded = [a for i, a in enumerate(actuator_names) if not model.actuator_forcelimited[i]]
    if unbounded:
        raise RobotModelError(f"actuators without a force range: {', '.join(unbounded)}")

    posture = [STANDING_POSTURE_RAD.get(j, 0.0) for j in joint_names]
    return RobotDescription(
        model_path=model_path,
        floating_base_joint=model.joint(free[0]).name,
        joint_names=joint_names,
        joint_groups=JOINT_GROUPS,
        position_lower=_read_only([model.jnt_range[i, 0] for i in joint_ids]),
        position_upper=_read_only([model.jnt_range[i, 1] for i in joint_ids]),
        actuator_names=actuator_names,
        actuator_joint_names=actuator_joints,
        effort_limits=_read_only([model.actuator_forcerange[i, 1] for i in range(model.nu)]),
        frames=FRAMES,
        sensor_names=SENSORS,
        camera_names=CAMERAS,
        sole_contact_sites=MappingProxyType(sole_sites),
        hand_types=HAND_TYPES,
        standing_posture=_read_only(posture),
        standing_pelvis_height_m=_standing_pelvis_height_m(model, joint_ids, posture),
        total_mass_kg=float(model.body_subtreemass[0]),
    )


def _standing_pelvis_height_m(
    model: mujoco.MjModel, joint_ids: list[int], posture: list[float]
) -> float:
    # height at which the lowest sole corner touches z = 0 with the pelvis upright
    data = mujoco.MjData(model)
    for joint_id, angle in zip(joint_ids, posture):
        data.qpos[model.jnt_qposadr[joint_id]] = angle
    mujoco.mj_kinematics(model, data)
    pelvis_z = data.xpos[model.body("pelvis").id][2]
    lowest = min(data.site_xpos[model.site(f"{side}_sole").id][2] for side in ("left", "right"))
    return float(pelvis_z - lowest)
