"""The simulated humanoid: a MuJoCo world stepped under joint commands, read out as LCM messages."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
import numpy.typing as npt

from lcmtypes import ground_truth_t, joint_command_t, sim_sensors_t, twist3d_t
from robot.model.door_latch import (
    DOOR_HINGE_JOINT,
    DOOR_INITIAL_ANGLE_NUMERIC,
    DOOR_LATCH_EQUALITY,
    DOOR_LEVER_JOINT,
    DOOR_LEVER_RELEASE_ANGLE_NUMERIC,
    DOOR_LEVER_RELEASE_ANGLE_RAD,
    next_latch_engaged,
)
from robot.model.model_errors import UnknownNameError
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.model.worlds import build_world
from robot.sim.lcm_conversions import pose3d, quaternion, vector3d, wrench3d
from robot.sim.sim_errors import CommandRejectedError, SimulationError

FloatArray = npt.NDArray[np.float64]

# the four force/torque sensors of sim_sensors_t: message field -> (force sensor, torque sensor)
WRENCH_SENSORS = {
    "left_ankle_wrench": ("left_ankle_force", "left_ankle_torque"),
    "right_ankle_wrench": ("right_ankle_force", "right_ankle_torque"),
    "left_wrist_wrench": ("left_wrist_force", "left_wrist_torque"),
    "right_wrist_wrench": ("right_wrist_force", "right_wrist_torque"),
}


_ONE_DOF_JOINT_TYPES = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))


def utime_of(time_s: float) -> int:
    """Microseconds of a simulation time, rounded so that k steps of dt give k*dt exactly [us]."""
    return int(round(time_s * 1e6))


@dataclass(frozen=True)
class Push:
    """A force held on a body for a while.

    Attributes:
        body_id: the MuJoCo body pushed.
        force_in_world_n: the force [N].
        point_in_body_m: where it acts, in the body frame [m].
        end_time_s: simulation time at which it stops [s].
    """

    body_id: int
    force_in_world_n: FloatArray
    point_in_body_m: FloatArray
    end_time_s: float


class Simulation:
    """Owns the MjModel/MjData of one world with the humanoid in it.

    Time is the simulation time (``data.time``); one ``step`` advances it by ``timestep_s``. The
    robot starts at the description's standing posture, pelvis upright over the origin, sole
    corners touching the floor. A joint command replaces the previous one as a whole (joints it
    does not name get no torque) and is held until the next: every physics step recomputes
    ``torque + kp (position - q) + kd (velocity - qd)`` from the current state and clamps it to
    the motor's force range. The door world's latch rule (``robot.model.door_latch``) runs before
    every physics step; a reset puts its panel at the world's start angle, latched only when
    closed.

    Args:
        world: the world name, see ``robot.model.worlds.build_world``.
        seed: seeds the world's randomized parameters.
        timestep_s: physics step [s].
        description: the robot description; loaded from the default MJCF when None.
        **world_params: world parameters, see ``build_world``.
    """

    def __init__(
        self,
        world: str = "flat",
        seed: int = 0,
        timestep_s: float = 0.002,
        description: RobotDescription | None = None,
        **world_params: Any,
    ) -> None:
        if not timestep_s > 0.0:
            raise SimulationError(f"timestep must be positive, got {timestep_s} s")
        self.description = description or load_robot_description()
        self.timestep_s = timestep_s
        self.paused = False
        self._load(world, seed, dict(world_params))

    # -- set-up ------------------------------------------------------------------------------

    def _load(self, world: str, seed: int, world_params: dict[str, Any]) -> None:
        xml = build_world(world, seed, humanoid_path=self.description.model_path, **world_params)
        self.world = world
        self.seed = seed
        self.world_params = world_params
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.model.opt.timestep = self.timestep_s
        self.data = mujoco.MjData(self.model)
        model, names = self.model, self.description.joint_names
        self._joint_ids = np.array([model.joint(n).id for n in names])
        self._qpos_adr = model.jnt_qposadr[self._joint_ids]
        self._dof_adr = model.jnt_dofadr[self._joint_ids]
        # the actuated joints, in the actuator order of the MJCF
        self._actuator_ids = np.arange(model.nu)
        actuated = [model.joint(model.actuator_trnid[a, 0]).name for a in self._actuator_ids]
        self.actuated_joint_names: tuple[str, ...] = tuple(actuated)
        self._actuator_of_joint = {name: a for a, name in enumerate(actuated)}
        self._act_qpos_adr = model.jnt_qposadr[model.actuator_trnid[:, 0]]
        self._act_dof_adr = model.jnt_dofadr[model.actuator_trnid[:, 0]]
        self.effort_limits = model.actuator_forcerange[:, 1].copy()
        base = model.joint(self.description.floating_base_joint)
        self._base_qpos_adr = int(base.qposadr[0])
        self._base_dof_adr = int(base.dofadr[0])
        self._pelvis_id = int(base.bodyid[0])
        self._sensor_slices = {
            name: slice(
                int(model.sensor(name).adr[0]),
                int(model.sensor(name).adr[0] + model.sensor(name).dim[0]),
            )
            for name in self.description.sensor_names
        }
        robot_joints = set(names) | {self.description.floating_base_joint}
        self._world_joint_ids = [
            j
            for j in range(model.njnt)
            if model.joint(j).name not in robot_joints
            and int(model.jnt_type[j]) in _ONE_DOF_JOINT_TYPES
        ]
        self._latch: tuple[int, int, int, float] | None = None
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, DOOR_LATCH_EQUALITY) >= 0:
            numeric = mujoco.mj_name2id(
                model, mujoco.mjtObj.mjOBJ_NUMERIC, DOOR_LEVER_RELEASE_ANGLE_NUMERIC
            )
            release_rad = (
                float(model.numeric_data[model.numeric_adr[numeric]])
                if numeric >= 0
                else DOOR_LEVER_RELEASE_ANGLE_RAD
            )
            self._latch = (
                model.equality(DOOR_LATCH_EQUALITY).id,
                int(model.jnt_qposadr[model.joint(DOOR_HINGE_JOINT).id]),
                int(model.jnt_qposadr[model.joint(DOOR_LEVER_JOINT).id]),
                release_rad,
            )
        initial = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, DOOR_INITIAL_ANGLE_NUMERIC)
        self._door_initial: tuple[int, float] | None = None
        if initial >= 0:
            self._door_initial = (
                int(model.jnt_qposadr[model.joint(DOOR_HINGE_JOINT).id]),
                float(model.numeric_data[model.numeric_adr[initial]]),
            )
        self._reset_state()

    def _reset_state(self) -> None:
        mujoco.mj_resetData(self.model, self.data)
        qpos = self.data.qpos
        qpos[self._base_qpos_adr : self._base_qpos_adr + 7] = (
            0.0,
            0.0,
            self.description.standing_pelvis_height_m,
            1.0,
            0.0,
            0.0,
            0.0,
        )
        qpos[self._qpos_adr] = self.description.standing_posture
        if self._door_initial is not None:
            hinge_adr, angle_rad = self._door_initial
            qpos[hinge_adr] = angle_rad
        if self._latch is not None:
            # a door that starts open starts unlatched, a closed one latched
            self.data.eq_active[self._latch[0]] = next_latch_engaged(
                False, 0.0, float(qpos[self._latch[1]])
            )
        self.tick = 0
        self._pushes: list[Push] = []
        self._torque_nm = np.zeros(self.model.nu)
        self._position_rad = np.zeros(self.model.nu)
        self._velocity_rad_s = np.zeros(self.model.nu)
        self._kp = np.zeros(self.model.nu)
        self._kd = np.zeros(self.model.nu)
        mujoco.mj_forward(self.model, self.data)

    def reset(self, world: str | None = None, seed: int | None = None, **world_params: Any) -> None:
        """Starts over at time 0 in the standing posture, with no command, push or pause.

        Args:
            world: a world to load instead of the current one; None keeps it.
            seed: a new seed for the world's random draws; None keeps it.
            **world_params: parameters of the world; a new world starts from its defaults.
        """
        self.paused = False
        if world is None and seed is None and not world_params:
            self._reset_state()
            return
        new_world = world or self.world
        params = world_params if new_world != self.world or world_params else self.world_params
        self._load(new_world, self.seed if seed is None else seed, dict(params))

    # -- time ----------------------------------------------------------------------------------

    @property
    def time_s(self) -> float:
        """Simulation time [s]."""
        return float(self.data.time)

    @property
    def utime(self) -> int:
        """Simulation time [us]."""
        return utime_of(self.data.time)

    def pause(self) -> None:
        """Stops ``step`` from advancing time until ``resume``."""
        self.paused = True

    def resume(self) -> None:
        """Lets ``step`` advance time again."""
        self.paused = False

    # -- inputs --------------------------------------------------------------------------------

    def apply(self, command: joint_command_t) -> None:
        """Makes a joint command the one every following step applies.

        Args:
            command: per-joint feed-forward torque, position and velocity targets and gains.

        Raises:
            CommandRejectedError: inconsistent array lengths, a joint that is unknown or not
                actuated, a joint named twice, a non-finite value or a negative gain; nothing
                of the command is applied then.
        """
        count = int(command.num_joints)
        names = list(command.joint_names)
        arrays = {
            "torque": command.torque,
            "position": command.position,
            "velocity": command.velocity,
            "kp": command.kp,
            "kd": command.kd,
        }
        wrong = [f"{key}[{len(v)}]" for key, v in arrays.items() if len(v) != count]
        if len(names) != count or wrong:
            raise CommandRejectedError(
                f"joint command has num_joints={count} but joint_names[{len(names)}] "
                f"{' '.join(wrong)}"
            )
        indices = []
        for name in names:
            if name not in self._actuator_of_joint:
                unknown = UnknownNameError("actuated joint", name, self.actuated_joint_names)
                raise CommandRejectedError(f"joint command: {unknown}")
            indices.append(self._actuator_of_joint[name])
        if len(set(indices)) != len(indices):
            twice = sorted({n for n in names if names.count(n) > 1})
            raise CommandRejectedError(f"joint command names {', '.join(twice)} more than once")
        values = {key: np.asarray(v, dtype=float) for key, v in arrays.items()}
        for key, array in values.items():
            bad = [names[i] for i in np.flatnonzero(~np.isfinite(array))]
            if bad:
                raise CommandRejectedError(
                    f"joint command {key} is not finite for {', '.join(bad)}"
                )
        for key in ("kp", "kd"):
            bad = [names[i] for i in np.flatnonzero(values[key] < 0.0)]
            if bad:
                raise CommandRejectedError(f"joint command {key} is negative for {', '.join(bad)}")
        index = np.array(indices, dtype=int)
        for target in (
            self._torque_nm,
            self._position_rad,
            self._velocity_rad_s,
            self._kp,
            self._kd,
        ):
            target[:] = 0.0
        self._torque_nm[index] = values["torque"]
        self._position_rad[index] = values["position"]
        self._velocity_rad_s[index] = values["velocity"]
        self._kp[index] = values["kp"]
        self._kd[index] = values["kd"]

    def push(
        self,
        body: str,
        force_in_world_n: npt.ArrayLike,
        duration_s: float,
        point_in_body_m: npt.ArrayLike = (0.0, 0.0, 0.0),
    ) -> None:
        """Holds a force on a body for ``duration_s`` of simulation time from now.

        Args:
            body: the body name, e.g. ``pelvis``.
            force_in_world_n: the force in world [N].
            duration_s: how long [s].
            point_in_body_m: point of application in the body frame [m].

        Raises:
            UnknownNameError: no such body.
            SimulationError: a non-finite force or point, or a negative duration.
        """
        body_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, body)
        if body_id < 0:
            known = [self.model.body(i).name for i in range(1, self.model.nbody)]
            raise UnknownNameError("body to push", body, known)
        force = np.asarray(force_in_world_n, dtype=float).reshape(3)
        point = np.asarray(point_in_body_m, dtype=float).reshape(3)
        if not (np.all(np.isfinite(force)) and np.all(np.isfinite(point))):
            raise SimulationError(f"push on {body!r} has a non-finite force or point")
        if not (math.isfinite(duration_s) and duration_s >= 0.0):
            raise SimulationError(f"push on {body!r} has duration {duration_s} s; expected >= 0")
        self._pushes.append(Push(body_id, force, point, self.time_s + duration_s))

    # -- stepping ------------------------------------------------------------------------------

    def joint_torques_nm(self) -> FloatArray:
        """The motor torques the current command asks for now, clamped, per actuator [N*m]."""
        q = self.data.qpos[self._act_qpos_adr]
        qd = self.data.qvel[self._act_dof_adr]
        tau = (
            self._torque_nm
            + self._kp * (self._position_rad - q)
            + self._kd * (self._velocity_rad_s - qd)
        )
        return np.clip(tau, -self.effort_limits, self.effort_limits)

    def step(self) -> bool:
        """Advances one physics step; does nothing while paused.

        Returns:
            Whether time advanced.
        """
        if self.paused:
            return False
        data = self.data
        data.ctrl[:] = self.joint_torques_nm()
        self._apply_pushes()
        if self._latch is not None:
            eq_id, hinge_adr, lever_adr, release_rad = self._latch
            data.eq_active[eq_id] = next_latch_engaged(
                bool(data.eq_active[eq_id]),
                float(data.qpos[lever_adr]),
                float(data.qpos[hinge_adr]),
                release_rad,
            )
        mujoco.mj_step(self.model, data)
        # sensors and frames of the new state, so what is published matches data.qpos and time
        mujoco.mj_forward(self.model, data)
        self.tick += 1
        return True

    def _apply_pushes(self) -> None:
        data = self.data
        data.xfrc_applied[:] = 0.0
        self._pushes = list(self.active_pushes)
        for push in self._pushes:
            rotation = data.xmat[push.body_id].reshape(3, 3)
            point_in_world = data.xpos[push.body_id] + rotation @ push.point_in_body_m
            # MuJoCo applies xfrc_applied at the body's centre of mass
            lever_arm = point_in_world - data.xipos[push.body_id]
            data.xfrc_applied[push.body_id, :3] += push.force_in_world_n
            data.xfrc_applied[push.body_id, 3:] += np.cross(lever_arm, push.force_in_world_n)

    @property
    def active_pushes(self) -> tuple[Push, ...]:
        """The pushes that still act on the next step."""
        return tuple(p for p in self._pushes if p.end_time_s > self.time_s + 1e-12)

    @property
    def latch_engaged(self) -> bool | None:
        """Whether the door latch holds the door; None in a world without a door."""
        if self._latch is None:
            return None
        return bool(self.data.eq_active[self._latch[0]])

    def joint_position(self, name: str) -> float:
        """The position of any single-DoF joint of the world, robot or not [rad or m]."""
        joint_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if joint_id < 0:
            known = [self.model.joint(i).name for i in range(self.model.njnt)]
            raise UnknownNameError("joint", name, known)
        return float(self.data.qpos[self.model.jnt_qposadr[joint_id]])

    def body_position_m(self, name: str) -> FloatArray:
        """A body's origin in world [m]."""
        body_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
        if body_id < 0:
            known = [self.model.body(i).name for i in range(self.model.nbody)]
            raise UnknownNameError("body", name, known)
        return self.data.xpos[body_id].copy()

    # -- outputs -------------------------------------------------------------------------------

    def _sensor(self, name: str) -> FloatArray:
        return self.data.sensordata[self._sensor_slices[name]]

    def sensors_message(self, utime: int | None = None) -> sim_sensors_t:
        """What the hardware would measure now, by the description's joint names.

        Args:
            utime: the stamp [us]; None stamps the simulation time.
        """
        data = self.data
        message = sim_sensors_t()
        message.utime = self.utime if utime is None else utime
        message.tick = self.tick
        message.num_joints = len(self.description.joint_names)
        message.joint_names = list(self.description.joint_names)
        message.position = data.qpos[self._qpos_adr].tolist()
        message.velocity = data.qvel[self._dof_adr].tolist()
        message.torque = data.qfrc_actuator[self._dof_adr].tolist()
        message.imu_orientation = quaternion(self._sensor("imu_orientation"))
        message.imu_angular_velocity = vector3d(self._sensor("imu_angular_velocity"))
        message.imu_linear_acceleration = vector3d(self._sensor("imu_linear_acceleration"))
        for field, (force, torque) in WRENCH_SENSORS.items():
            setattr(message, field, wrench3d(self._sensor(force), self._sensor(torque)))
        return message

    def ground_truth_message(self, utime: int | None = None) -> ground_truth_t:
        """The true state of robot and world now, for metrics and tests only.

        Args:
            utime: the stamp [us]; None stamps the simulation time.
        """
        model, data = self.model, self.data
        mujoco.mj_subtreeVel(model, data)
        message = ground_truth_t()
        message.utime = self.utime if utime is None else utime
        message.world_name = self.world
        pelvis = self._pelvis_id
        message.pelvis_pose = pose3d(data.xpos[pelvis], data.xquat[pelvis])
        rotation = data.xmat[pelvis].reshape(3, 3)
        base_velocity = data.qvel[self._base_dof_adr : self._base_dof_adr + 6]
        twist = twist3d_t()
        # a free joint's linear velocity is in world, its angular velocity in the body frame
        twist.linear = vector3d(rotation.T @ base_velocity[:3])
        twist.angular = vector3d(base_velocity[3:])
        message.pelvis_twist = twist
        message.center_of_mass = vector3d(data.subtree_com[pelvis])
        message.center_of_mass_velocity = vector3d(data.subtree_linvel[pelvis])
        message.num_joints = len(self.description.joint_names)
        message.joint_names = list(self.description.joint_names)
        message.position = data.qpos[self._qpos_adr].tolist()
        message.velocity = data.qvel[self._dof_adr].tolist()
        bodies = range(1, model.nbody)
        message.num_bodies = len(bodies)
        message.body_names = [model.body(i).name for i in bodies]
        message.body_poses = [pose3d(data.xpos[i], data.xquat[i]) for i in bodies]
        message.num_world_joints = len(self._world_joint_ids)
        message.world_joint_names = [model.joint(j).name for j in self._world_joint_ids]
        message.world_joint_positions = [
            float(data.qpos[model.jnt_qposadr[j]]) for j in self._world_joint_ids
        ]
        return message
