"""The state estimator: pelvis pose and twist, joints and foot contacts from sensors alone."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import quaternion_t, robot_state_estimate_t, twist3d_t, vector3d_t
from robot.command_api.lcm_conversions import pose_message, vector_message
from robot.estimation.estimation_errors import EstimationError
from robot.estimation.foot_switch import FootSwitch
from robot.model.model_errors import RobotModelError
from robot.model.pinocchio_model import (
    load_pinocchio_model,
    rotation_imu_to_pelvis,
    sensor_site,
)
from robot.model.robot_description import SIDES, RobotDescription

FloatArray = npt.NDArray[np.float64]

GRAVITY_M_PER_S2 = 9.81
_SOLE_FRAMES = {"LEFT": "LeftSole", "RIGHT": "RightSole"}
_WRENCH_FIELDS = {"LEFT": "left_ankle_wrench", "RIGHT": "right_ankle_wrench"}
_ANKLE_FORCE_SENSORS = {"LEFT": "left_ankle_force", "RIGHT": "right_ankle_force"}
# a sender's rounding is fine; a zero or garbage quaternion is a bug worth refusing
_UNIT_QUATERNION_TOLERANCE = 1e-2


def _vector(message: vector3d_t, what: str) -> FloatArray:
    values = np.array([message.x, message.y, message.z], dtype=float)
    if not np.all(np.isfinite(values)):
        raise EstimationError(f"{what} is not finite ({values})")
    return values


def _rotation(message: quaternion_t, what: str) -> FloatArray:
    values = np.array([message.w, message.x, message.y, message.z], dtype=float)
    if not np.all(np.isfinite(values)):
        raise EstimationError(f"{what} is not finite ({values})")
    norm = float(np.linalg.norm(values))
    if abs(norm - 1.0) > _UNIT_QUATERNION_TOLERANCE:
        raise EstimationError(f"{what} is not a unit quaternion (norm {norm:.3g})")
    w, x, y, z = values / norm
    return np.asarray(pin.Quaternion(w, x, y, z).matrix(), dtype=float)


class StateEstimator:
    """Estimates the floating base from the IMU and the leg kinematics of the feet in contact.

    Orientation is the IMU's, moved from the IMU site to the pelvis frame. While a foot is in
    contact its sole is taken as fixed in world: its world position is latched from the current
    estimate when the contact starts, and the pelvis position is the latched sole position minus
    the sole's offset from the pelvis by forward kinematics, averaged over the feet in contact.
    With no foot in contact the pelvis coasts on the gravity-compensated IMU acceleration. The
    pelvis twist is the gyro (angular) and, for the linear part, the velocity that keeps the
    contact soles still given the filtered joint velocities.

    The first message sets the initial condition: both feet in contact, the pelvis above
    ``initial_pelvis_xy_m`` at the height that puts the lower sole on z = 0 (the standing height
    in the standing posture). A message older than the previous one (a simulator reset) starts
    over from that initial condition. Only the sensor message is read, never a true base pose.

    Args:
        description: the robot description (its MJCF gives the kinematics and sensor sites).
        initial_pelvis_xy_m: pelvis position over the ground at start, in world [m].
        velocity_cutoff_hz: cutoff of the first-order low-pass on the joint velocities [Hz].
        contact_on_fraction: load closing a foot switch, fraction of body weight [-].
        contact_off_fraction: load opening a foot switch, fraction of body weight [-].
        debounce_ticks: ticks past a threshold before a foot switch changes [-].
    """

    def __init__(
        self,
        description: RobotDescription,
        *,
        initial_pelvis_xy_m: Sequence[float] = (0.0, 0.0),
        velocity_cutoff_hz: float = 50.0,
        contact_on_fraction: float = 0.2,
        contact_off_fraction: float = 0.1,
        debounce_ticks: int = 3,
    ) -> None:
        if not velocity_cutoff_hz > 0.0:
            raise ValueError(f"velocity cutoff must be positive, got {velocity_cutoff_hz} Hz")
        if len(initial_pelvis_xy_m) != 2:
            raise ValueError(f"initial_pelvis_xy_m needs 2 values, got {initial_pelvis_xy_m}")
        self.description = description
        self.initial_pelvis_xy_m = np.array(initial_pelvis_xy_m, dtype=float)
        self.velocity_time_constant_s = 1.0 / (2.0 * math.pi * velocity_cutoff_hz)
        self.model = load_pinocchio_model(description)
        self.data = self.model.createData()
        # the gyro and accelerometer sit on the IMU site (checked there), so their axes agree
        self.rotation_imu_to_pelvis: FloatArray = rotation_imu_to_pelvis(description, self.model)
        self._sole_frames = {
            side: self._frame_id(description.frame(_SOLE_FRAMES[side]).mjcf_names[0])
            for side in SIDES
        }
        self._ankle_frames = {
            side: self._frame_id(sensor_site(description, _ANKLE_FORCE_SENSORS[side]))
            for side in SIDES
        }
        weight_n = description.total_mass_kg * GRAVITY_M_PER_S2
        self.foot_switches = {
            side: FootSwitch(
                weight_n,
                on_fraction=contact_on_fraction,
                off_fraction=contact_off_fraction,
                debounce_ticks=debounce_ticks,
            )
            for side in SIDES
        }
        self._joint_index = {name: i for i, name in enumerate(description.joint_names)}
        self._leg_joints = set(description.joint_group("left_leg")) | set(
            description.joint_group("right_leg")
        )
        self.reset()

    def _frame_id(self, name: str) -> int:
        if not self.model.existFrame(name):
            raise RobotModelError(f"frame {name!r} is not in the pinocchio model")
        return int(self.model.getFrameId(name))

    def reset(self) -> None:
        """Forgets everything; the next message sets the initial condition again."""
        self.utime: int | None = None
        self.pelvis_position_in_world_m = np.zeros(3)
        self.pelvis_rotation_in_world: FloatArray = np.eye(3)
        self.pelvis_linear_velocity_in_world_m_per_s = np.zeros(3)
        self.joint_positions_rad = np.array(self.description.standing_posture, dtype=float)
        self.joint_velocities_rad_per_s = np.zeros(len(self.description.joint_names))
        self.sole_positions_in_world_m: dict[str, FloatArray] = {}
        for switch in self.foot_switches.values():
            switch.reset(in_contact=True)

    @property
    def foot_in_contact(self) -> dict[str, bool]:
        """Debounced contact state per side (LEFT, RIGHT)."""
        return {side: switch.in_contact for side, switch in self.foot_switches.items()}

    def _joint_arrays(self, sensors: Any) -> tuple[FloatArray, FloatArray]:
        names = list(sensors.joint_names)
        count = int(sensors.num_joints)
        if not (len(names) == count == len(sensors.position) == len(sensors.velocity)):
            raise EstimationError(
                f"joint arrays disagree: num_joints {count}, {len(names)} names, "
                f"{len(sensors.position)} positions, {len(sensors.velocity)} velocities"
            )
        if tuple(names) == self.description.joint_names:
            # every joint in model order (what the sim sends): whole arrays, checked at once
            positions = np.array(sensors.position, dtype=float)
            velocities = np.array(sensors.velocity, dtype=float)
            if np.isfinite(positions).all() and np.isfinite(velocities).all():
                return positions, velocities
        positions = self.joint_positions_rad.copy()
        # a joint the message leaves out keeps its last value and is taken as still
        velocities = np.zeros(len(self.description.joint_names))
        seen: set[str] = set()
        for name, position, velocity in zip(names, sensors.position, sensors.velocity):
            index = self._joint_index.get(name)
            if index is None:
                raise EstimationError(
                    f"unknown joint {name!r}; known: {', '.join(self.description.joint_names)}"
                )
            if not (math.isfinite(position) and math.isfinite(velocity)):
                raise EstimationError(f"joint {name!r} reading is not finite")
            positions[index], velocities[index] = position, velocity
            seen.add(name)
        missing = sorted(self._leg_joints - seen)
        if missing:
            raise EstimationError(f"leg joints missing from the message: {', '.join(missing)}")
        return positions, velocities

    def update(self, sensors: Any) -> robot_state_estimate_t:
        """Estimates the state at the sensors' utime.

        Args:
            sensors: a decoded ``sim_sensors_t`` (or anything with its fields).

        Returns:
            The ROBOT_STATE message, stamped with the sensors' utime.

        Raises:
            EstimationError: the message is unusable; the estimate is unchanged.
        """
        utime = int(sensors.utime)
        if self.utime is not None and utime == self.utime:
            raise EstimationError(f"sensor utime {utime} repeats the previous message's")
        positions, raw_velocities = self._joint_arrays(sensors)
        rotation_imu = _rotation(sensors.imu_orientation, "imu_orientation")
        gyro_imu = _vector(sensors.imu_angular_velocity, "imu_angular_velocity")
        specific_force_imu = _vector(sensors.imu_linear_acceleration, "imu_linear_acceleration")
        ankle_forces = {
            side: _vector(getattr(sensors, field).force, f"{field}.force")
            for side, field in _WRENCH_FIELDS.items()
        }
        if self.utime is not None and utime < self.utime:
            self.reset()
            positions, raw_velocities = self._joint_arrays(sensors)

        first = self.utime is None
        dt_s = 0.0 if self.utime is None else (utime - self.utime) * 1e-6
        if first:
            velocities = raw_velocities
        else:
            alpha = dt_s / (dt_s + self.velocity_time_constant_s)
            velocities = self.joint_velocities_rad_per_s + alpha * (
                raw_velocities - self.joint_velocities_rad_per_s
            )
        rotation = rotation_imu @ self.rotation_imu_to_pelvis.T
        angular_velocity_local = self.rotation_imu_to_pelvis @ gyro_imu

        # kinematics about the previous position; only offsets from the pelvis are used below
        previous_position = self.pelvis_position_in_world_m
        q = np.concatenate([previous_position, pin.Quaternion(rotation).coeffs(), positions])
        pin.computeJointJacobians(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        sole_offsets = {
            side: self.data.oMf[frame].translation - previous_position
            for side, frame in self._sole_frames.items()
        }
        was_in_contact = self.foot_in_contact
        for side, switch in self.foot_switches.items():
            force_in_world = self.data.oMf[self._ankle_frames[side]].rotation @ ankle_forces[side]
            # the sensor measures what the foot exerts on the leg: the load is its downward part
            switch.update(float(-force_in_world[2]))
        in_contact = [side for side, contact in self.foot_in_contact.items() if contact]

        if first:
            lowest_offset_m = min(offset[2] for offset in sole_offsets.values())
            previous_position = np.array([*self.initial_pelvis_xy_m, -lowest_offset_m])
            was_in_contact = {side: False for side in SIDES}
        for side in SIDES:
            if self.foot_in_contact[side] and not was_in_contact[side]:
                self.sole_positions_in_world_m[side] = previous_position + sole_offsets[side]
            elif not self.foot_in_contact[side]:
                self.sole_positions_in_world_m.pop(side, None)

        if in_contact:
            position = np.mean(
                [self.sole_positions_in_world_m[s] - sole_offsets[s] for s in in_contact], axis=0
            )
            linear_local = np.mean(
                [
                    self._contact_velocity_local(s, rotation, angular_velocity_local, velocities)
                    for s in in_contact
                ],
                axis=0,
            )
            self.pelvis_linear_velocity_in_world_m_per_s = rotation @ linear_local
        else:
            acceleration_in_world = rotation_imu @ specific_force_imu - np.array(
                [0.0, 0.0, GRAVITY_M_PER_S2]
            )
            self.pelvis_linear_velocity_in_world_m_per_s = (
                self.pelvis_linear_velocity_in_world_m_per_s + acceleration_in_world * dt_s
            )
            position = previous_position + self.pelvis_linear_velocity_in_world_m_per_s * dt_s
            linear_local = rotation.T @ self.pelvis_linear_velocity_in_world_m_per_s

        self.utime = utime
        self.pelvis_position_in_world_m = np.asarray(position, dtype=float)
        self.pelvis_rotation_in_world = rotation
        self.joint_positions_rad = positions
        self.joint_velocities_rad_per_s = velocities
        return self._message(linear_local, angular_velocity_local)

    def _contact_velocity_local(
        self,
        side: str,
        rotation: FloatArray,
        angular_velocity_local: FloatArray,
        joint_velocities: FloatArray,
    ) -> FloatArray:
        # the base velocity (pelvis frame) that leaves this sole still: with the free flyer's
        # linear columns equal to the pelvis rotation, R v + J_w w + J_q qd = 0
        jacobian = pin.getFrameJacobian(
            self.model, self.data, self._sole_frames[side], pin.LOCAL_WORLD_ALIGNED
        )
        sole_velocity_without_base = (
            jacobian[:3, 3:6] @ angular_velocity_local + jacobian[:3, 6:] @ joint_velocities
        )
        return np.asarray(-rotation.T @ sole_velocity_without_base, dtype=float)

    def _message(
        self, linear_local: FloatArray, angular_velocity_local: FloatArray
    ) -> robot_state_estimate_t:
        message = robot_state_estimate_t()
        message.utime = self.utime
        message.pelvis_pose = pose_message(
            pin.SE3(self.pelvis_rotation_in_world, self.pelvis_position_in_world_m)
        )
        twist = twist3d_t()
        twist.linear = vector_message(linear_local)
        twist.angular = vector_message(angular_velocity_local)
        message.pelvis_twist = twist
        message.num_joints = len(self.description.joint_names)
        message.joint_names = list(self.description.joint_names)
        message.position = [float(v) for v in self.joint_positions_rad]
        message.velocity = [float(v) for v in self.joint_velocities_rad_per_s]
        contact = self.foot_in_contact
        message.left_foot_in_contact = contact["LEFT"]
        message.right_foot_in_contact = contact["RIGHT"]
        return message
