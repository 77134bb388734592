"""A joint-PD hold of the standing posture with contact-consistent gravity compensation."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import joint_command_t
from robot.control.pd_stand.pd_stand_errors import PdStandError
from robot.model.pinocchio_model import load_pinocchio_model, rotation_imu_to_pelvis
from robot.model.robot_description import SIDES, RobotDescription

FloatArray = npt.NDArray[np.float64]

# the sim's author measured that legs and spine need this stiffness to carry the body
DEFAULT_GAINS: Mapping[str, tuple[float, float]] = {
    "left_leg": (1500.0, 40.0),
    "right_leg": (1500.0, 40.0),
    "spine": (1500.0, 40.0),
}
# kp [N*m/rad], kd [N*m*s/rad] of the joints in no group above (neck, arms, hands)
DEFAULT_OTHER_GAINS = (100.0, 5.0)
_SOLE_FRAMES = {"LEFT": "LeftSole", "RIGHT": "RightSole"}


class PdStandController:
    """Holds every actuated joint at the standing posture; pure, one command per sensor message.

    The command is ``torque + kp (posture - q) + kd (0 - qd)``, evaluated by the simulator every
    physics step. The feed-forward ``torque`` is gravity compensation at the measured joint
    angles with the pelvis orientation of the IMU: pinocchio's ``rnea`` at zero velocity and
    acceleration, with the gravity wrench on the (unactuated) free flyer carried by the two soles
    (least-norm sole wrenches), so the leg torques hold the body up rather than hold the legs up
    under a fixed pelvis. It is clamped so that feed-forward plus PD at the current state stays
    within the effort limits.

    Args:
        description: the robot description (model path, posture, groups, effort limits).
        gains: joint group to (kp [N*m/rad], kd [N*m*s/rad]); groups not named use ``other_gains``.
        other_gains: (kp, kd) of the remaining joints.
        gravity_compensation: add the feed-forward torque; False gives plain PD.
    """

    def __init__(
        self,
        description: RobotDescription,
        *,
        gains: Mapping[str, tuple[float, float]] = DEFAULT_GAINS,
        other_gains: tuple[float, float] = DEFAULT_OTHER_GAINS,
        gravity_compensation: bool = True,
    ) -> None:
        self.description = description
        self.gravity_compensation = gravity_compensation
        self.joint_names: tuple[str, ...] = tuple(description.actuator_joint_names)
        self.effort_limits = np.array(description.effort_limits, dtype=float)
        joint_index = {name: i for i, name in enumerate(description.joint_names)}
        self._joint_index = [joint_index[name] for name in self.joint_names]
        self.target_position_rad = np.array(description.standing_posture, dtype=float)[
            self._joint_index
        ]
        self.kp = np.full(len(self.joint_names), float(other_gains[0]))
        self.kd = np.full(len(self.joint_names), float(other_gains[1]))
        actuated = {name: i for i, name in enumerate(self.joint_names)}
        for group, (kp, kd) in gains.items():
            if not (math.isfinite(kp) and math.isfinite(kd) and kp >= 0.0 and kd >= 0.0):
                raise PdStandError(f"gains of {group!r} must be finite and >= 0, got {kp}, {kd}")
            for name in description.joint_group(group):
                if name in actuated:
                    self.kp[actuated[name]], self.kd[actuated[name]] = kp, kd
        self.model = load_pinocchio_model(description)
        self.data = self.model.createData()
        # pinocchio velocity index of each actuated joint (after the 6 free-flyer DoFs)
        self._dof_index = np.array([6 + i for i in self._joint_index])
        self._sole_frames = [
            int(self.model.getFrameId(description.frame(_SOLE_FRAMES[side]).mjcf_names[0]))
            for side in SIDES
        ]
        self.rotation_imu_to_pelvis: FloatArray = rotation_imu_to_pelvis(description, self.model)

    def _measured(self, sensors: Any) -> tuple[FloatArray, FloatArray, FloatArray]:
        names = list(sensors.joint_names)
        count = int(sensors.num_joints)
        if not (len(names) == count == len(sensors.position) == len(sensors.velocity)):
            raise PdStandError(
                f"joint arrays disagree: num_joints {count}, {len(names)} names, "
                f"{len(sensors.position)} positions, {len(sensors.velocity)} velocities"
            )
        index = {name: i for i, name in enumerate(self.description.joint_names)}
        q = np.array(self.description.standing_posture, dtype=float)
        qd = np.zeros(len(q))
        for name, position, velocity in zip(names, sensors.position, sensors.velocity):
            if name not in index:
                raise PdStandError(
                    f"unknown joint {name!r}; known: {', '.join(self.description.joint_names)}"
                )
            if not (math.isfinite(position) and math.isfinite(velocity)):
                raise PdStandError(f"joint {name!r} reading is not finite")
            q[index[name]], qd[index[name]] = position, velocity
        imu = sensors.imu_orientation
        wxyz = np.array([imu.w, imu.x, imu.y, imu.z], dtype=float)
        norm = float(np.linalg.norm(wxyz))
        if not (np.all(np.isfinite(wxyz)) and abs(norm - 1.0) < 1e-2):
            raise PdStandError(f"IMU orientation is not a unit quaternion ({wxyz})")
        w, x, y, z = wxyz / norm
        rotation_imu = np.array(pin.Quaternion(w, x, y, z).matrix())
        return q, qd, rotation_imu @ self.rotation_imu_to_pelvis.T

    def gravity_torques_nm(
        self, joint_positions_rad: Sequence[float] | FloatArray, pelvis_rotation: FloatArray
    ) -> FloatArray:
        """Joint torques holding the robot still on both soles, per actuated joint [N*m].

        Args:
            joint_positions_rad: every joint, in the description's order [rad].
            pelvis_rotation: pelvis orientation in world (3x3) [-].
        """
        model, data = self.model, self.data
        quaternion = pin.Quaternion(np.asarray(pelvis_rotation, dtype=float))
        quaternion.normalize()
        q = np.concatenate([np.zeros(3), quaternion.coeffs(), np.asarray(joint_positions_rad)])
        zero = np.zeros(model.nv)
        gravity = np.array(pin.rnea(model, data, q, zero, zero))
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        jacobian = np.vstack(
            [
                pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)
                for frame in self._sole_frames
            ]
        )
        # the sole wrenches that balance gravity on the free flyer, least norm
        wrenches = np.linalg.lstsq(jacobian[:, :6].T, gravity[:6], rcond=None)[0]
        torques = gravity - jacobian.T @ wrenches
        return np.asarray(torques[self._dof_index], dtype=float)

    def command(self, sensors: Any) -> joint_command_t:
        """The joint command answering a decoded ``sim_sensors_t``, stamped with its utime.

        Raises:
            PdStandError: inconsistent arrays, an unknown joint, a non-finite reading or a bad
                IMU quaternion.
        """
        q_all, qd_all, pelvis_rotation = self._measured(sensors)
        q, qd = q_all[self._joint_index], qd_all[self._joint_index]
        feed_forward = np.zeros(len(self.joint_names))
        if self.gravity_compensation:
            feed_forward = self.gravity_torques_nm(q_all, pelvis_rotation)
        pd_now = self.kp * (self.target_position_rad - q) - self.kd * qd
        limits = self.effort_limits
        feed_forward = np.clip(feed_forward + pd_now, -limits, limits) - pd_now
        message = joint_command_t()
        message.utime = int(sensors.utime)
        message.num_joints = len(self.joint_names)
        message.joint_names = list(self.joint_names)
        message.torque = feed_forward.tolist()
        message.position = self.target_position_rad.tolist()
        message.velocity = [0.0] * len(self.joint_names)
        message.kp = self.kp.tolist()
        message.kd = self.kd.tolist()
        return message
