"""Tests of the state estimator against a MuJoCo humanoid held standing by joint PD."""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np
import numpy.typing as npt
import pytest

from lcmtypes import quaternion_t, sim_sensors_t, vector3d_t, wrench3d_t
from robot.estimation.estimation_errors import EstimationError
from robot.estimation.state_estimator import StateEstimator
from robot.model.robot_description import RobotDescription, load_robot_description
from robot.model.worlds import build_world

FloatArray = npt.NDArray[np.float64]
SIM_STEPS_PER_S = 500


def _vector(values: FloatArray) -> vector3d_t:
    message = vector3d_t()
    message.x, message.y, message.z = (float(v) for v in values)
    return message


class StandingSim:
    """The flat world stepped by MuJoCo under a stiff joint PD towards per-joint targets.

    Attributes:
        targets_rad: PD targets per description joint, the standing posture at start.
        pelvis_hold: when set, a spring-damper on the pelvis holds it at its start pose.
    """

    def __init__(self, description: RobotDescription) -> None:
        self.description = description
        self.model = mujoco.MjModel.from_xml_string(build_world("flat"))
        self.data = mujoco.MjData(self.model)
        joint_ids = [self.model.joint(name).id for name in description.joint_names]
        self._qpos = np.array([self.model.jnt_qposadr[j] for j in joint_ids])
        self._qvel = np.array([self.model.jnt_dofadr[j] for j in joint_ids])
        actuated = [description.joint_index(n) for n in description.actuator_joint_names]
        self._actuated = np.array(actuated)
        limits = np.array(description.effort_limits)
        # stiff where the motors are strong (legs, spine), soft on arms, neck and fingers
        self._kp = np.where(limits >= 150.0, 1500.0, np.where(limits >= 40.0, 200.0, 5.0))
        self._kd = 0.05 * self._kp
        self.targets_rad = np.array(description.standing_posture, dtype=float)
        self.data.qpos[self._qpos] = description.standing_posture
        # a millimetre into the floor, so the feet carry the robot from the first tick
        self.data.qpos[2] = description.standing_pelvis_height_m - 0.001
        self.pelvis_hold = False
        self._pelvis_id = self.model.body("pelvis").id
        mujoco.mj_forward(self.model, self.data)
        self._hold_position = self.data.xpos[self._pelvis_id].copy()

    def step(self, count: int = 1) -> None:
        """Steps the physics ``count`` times under the PD (and the pelvis hold)."""
        for _ in range(count):
            q = self.data.qpos[self._qpos][self._actuated]
            qd = self.data.qvel[self._qvel][self._actuated]
            target = self.targets_rad[self._actuated]
            self.data.ctrl[:] = self._kp * (target - q) - self._kd * qd
            self.data.xfrc_applied[self._pelvis_id] = 0.0
            if self.pelvis_hold:
                position_error = self._hold_position - self.data.xpos[self._pelvis_id]
                self.data.xfrc_applied[self._pelvis_id, :3] = (
                    20000.0 * position_error - 2000.0 * self.data.qvel[:3]
                )
                # hold upright: pull the pelvis z axis back to world z
                z_axis = self.data.xmat[self._pelvis_id].reshape(3, 3)[:, 2]
                self.data.xfrc_applied[self._pelvis_id, 3:] = (
                    2000.0 * np.cross(z_axis, [0.0, 0.0, 1.0]) - 200.0 * self.data.qvel[3:6]
                )
            mujoco.mj_step(self.model, self.data)

    def _sensor(self, name: str) -> FloatArray:
        sensor = self.model.sensor(name)
        start = self.model.sensor_adr[sensor.id]
        return np.array(self.data.sensordata[start : start + self.model.sensor_dim[sensor.id]])

    def _wrench(self, prefix: str) -> wrench3d_t:
        message = wrench3d_t()
        message.force = _vector(self._sensor(f"{prefix}_force"))
        message.torque = _vector(self._sensor(f"{prefix}_torque"))
        return message

    def sensors(self) -> sim_sensors_t:
        """The sensor message of the current state, as the sim publishes it."""
        message = sim_sensors_t()
        message.utime = int(round(self.data.time * 1e6))
        message.tick = int(round(self.data.time / self.model.opt.timestep))
        names = self.description.joint_names
        message.num_joints = len(names)
        message.joint_names = list(names)
        message.position = [float(v) for v in self.data.qpos[self._qpos]]
        message.velocity = [float(v) for v in self.data.qvel[self._qvel]]
        message.torque = [float(v) for v in self.data.qfrc_actuator[self._qvel]]
        orientation = quaternion_t()
        w, x, y, z = self._sensor("imu_orientation")
        orientation.w, orientation.x, orientation.y, orientation.z = w, x, y, z
        message.imu_orientation = orientation
        message.imu_angular_velocity = _vector(self._sensor("imu_angular_velocity"))
        message.imu_linear_acceleration = _vector(self._sensor("imu_linear_acceleration"))
        message.left_ankle_wrench = self._wrench("left_ankle")
        message.right_ankle_wrench = self._wrench("right_ankle")
        message.left_wrist_wrench = self._wrench("left_wrist")
        message.right_wrist_wrench = self._wrench("right_wrist")
        return message

    def true_pelvis(self) -> tuple[FloatArray, FloatArray]:
        """The true pelvis position [m] and rotation matrix in world, for checking only."""
        return (
            self.data.xpos[self._pelvis_id].copy(),
            self.data.xmat[self._pelvis_id].reshape(3, 3).copy(),
        )


@pytest.fixture(scope="module")
def description() -> RobotDescription:
    return load_robot_description()


@pytest.fixture
def standing_sim(description: RobotDescription) -> Callable[[], StandingSim]:
    return lambda: StandingSim(description)


def _angle_deg(rotation_a: np.ndarray, rotation_b: np.ndarray) -> float:
    cosine = (np.trace(rotation_a.T @ rotation_b) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))


def _track(
    sim: StandingSim,
    estimator: StateEstimator,
    steps: int,
    drive: Callable[[int], None] | None = None,
) -> tuple[float, float]:
    """Steps sim and estimator together; the largest position [m] and orientation [deg] error."""
    position_error_m, orientation_error_deg = 0.0, 0.0
    for step in range(steps):
        if drive is not None:
            drive(step)
        sim.step()
        estimator.update(sim.sensors())
        true_position, true_rotation = sim.true_pelvis()
        position_error_m = max(
            position_error_m,
            float(np.linalg.norm(true_position - estimator.pelvis_position_in_world_m)),
        )
        orientation_error_deg = max(
            orientation_error_deg,
            _angle_deg(true_rotation, estimator.pelvis_rotation_in_world),
        )
    return position_error_m, orientation_error_deg


def test_standing_still_tracks_the_true_pelvis_within_a_centimetre_and_a_degree(
    description: RobotDescription, standing_sim: Callable[[], StandingSim]
) -> None:
    sim, estimator = standing_sim(), StateEstimator(description)
    position_error_m, orientation_error_deg = _track(sim, estimator, 2 * SIM_STEPS_PER_S)
    print(f"standing: {position_error_m * 1e3:.2f} mm, {orientation_error_deg:.2g} deg")
    assert position_error_m < 0.01
    assert orientation_error_deg < 1.0
    assert estimator.foot_in_contact == {"LEFT": True, "RIGHT": True}


def test_swaying_hips_keep_the_position_error_within_two_centimetres(
    description: RobotDescription, standing_sim: Callable[[], StandingSim]
) -> None:
    sim, estimator = standing_sim(), StateEstimator(description)
    base = sim.targets_rad.copy()
    index = {name: description.joint_index(name) for name in description.joint_names}

    def sway(step: int) -> None:
        # side to side (hip roll, ankle roll keeps the soles flat) and a slow shallow squat
        t_s = step / SIM_STEPS_PER_S
        roll_rad = 0.03 * np.sin(2.0 * np.pi * 0.5 * t_s)
        squat_rad = 0.1 * (1.0 - np.cos(2.0 * np.pi * 0.25 * t_s))
        for side in ("left", "right"):
            sim.targets_rad[index[f"{side}_hip_roll"]] = base[index[f"{side}_hip_roll"]] + roll_rad
            sim.targets_rad[index[f"{side}_ankle_roll"]] = (
                base[index[f"{side}_ankle_roll"]] - roll_rad
            )
            sim.targets_rad[index[f"{side}_hip_pitch"]] = (
                base[index[f"{side}_hip_pitch"]] - squat_rad
            )
            sim.targets_rad[index[f"{side}_knee"]] = base[index[f"{side}_knee"]] + 2 * squat_rad
            sim.targets_rad[index[f"{side}_ankle_pitch"]] = (
                base[index[f"{side}_ankle_pitch"]] - squat_rad
            )

    position_error_m, orientation_error_deg = _track(sim, estimator, 4 * SIM_STEPS_PER_S, sway)
    print(f"swaying: {position_error_m * 1e3:.2f} mm, {orientation_error_deg:.2g} deg")
    true_position, _ = sim.true_pelvis()
    assert true_position[2] > 0.8, "the robot fell; the test's sway is too strong"
    assert position_error_m < 0.02
    assert orientation_error_deg < 1.0


def test_a_lifted_foot_opens_its_switch_after_the_debounce(
    description: RobotDescription, standing_sim: Callable[[], StandingSim]
) -> None:
    # a spring on the pelvis stands in for balance, which a joint PD alone cannot do on one leg
    sim, estimator = standing_sim(), StateEstimator(description, debounce_ticks=3)
    sim.pelvis_hold = True
    _track(sim, estimator, SIM_STEPS_PER_S // 2)
    assert estimator.foot_in_contact == {"LEFT": True, "RIGHT": True}
    sim.targets_rad[description.joint_index("left_hip_pitch")] -= 0.4
    sim.targets_rad[description.joint_index("left_knee")] += 0.8
    lifted: list[bool] = []
    loads_low: list[bool] = []
    switch = estimator.foot_switches["LEFT"]
    for _ in range(SIM_STEPS_PER_S // 2):
        sim.step()
        sensors = sim.sensors()
        estimator.update(sensors)
        loads_low.append(-sensors.left_ankle_wrench.force.z < switch.off_threshold_n)
        lifted.append(not estimator.foot_in_contact["LEFT"])
    assert lifted[-1] and estimator.foot_in_contact["RIGHT"]
    first_low = loads_low.index(True)
    assert lifted.index(True) == first_low + 2, "opens on the third low tick"
    position_error_m, _ = _track(sim, estimator, SIM_STEPS_PER_S // 2)
    print(f"one foot lifted: {position_error_m * 1e3:.2f} mm")
    assert position_error_m < 0.02


def test_the_estimator_is_built_from_the_description_alone(
    description: RobotDescription,
) -> None:
    # no MuJoCo model or data goes in, so no true base pose can come out of it
    estimator = StateEstimator(description)
    state = estimator.update(_standing_sensors(description, utime=1000))
    assert state.utime == 1000
    assert state.pelvis_pose.position.z == pytest.approx(description.standing_pelvis_height_m)
    assert state.left_foot_in_contact and state.right_foot_in_contact


def test_unusable_messages_are_refused_and_leave_the_estimate_unchanged(
    description: RobotDescription,
) -> None:
    estimator = StateEstimator(description)
    estimator.update(_standing_sensors(description, utime=1000))
    before = estimator.pelvis_position_in_world_m.copy()
    with pytest.raises(EstimationError, match="repeats"):
        estimator.update(_standing_sensors(description, utime=1000))
    nan = _standing_sensors(description, utime=2000)
    nan.imu_angular_velocity.x = float("nan")
    with pytest.raises(EstimationError, match="not finite"):
        estimator.update(nan)
    unknown = _standing_sensors(description, utime=2000)
    unknown.joint_names[0] = "left_hip_yaww"
    with pytest.raises(EstimationError, match="unknown joint 'left_hip_yaww'"):
        estimator.update(unknown)
    np.testing.assert_array_equal(estimator.pelvis_position_in_world_m, before)
    assert estimator.utime == 1000


def _standing_sensors(description: RobotDescription, utime: int) -> sim_sensors_t:
    """A still robot in the standing posture with its weight on both feet, built by hand."""
    message = sim_sensors_t()
    message.utime, message.tick = utime, utime // 2000
    message.num_joints = len(description.joint_names)
    message.joint_names = list(description.joint_names)
    message.position = [float(v) for v in description.standing_posture]
    message.velocity = [0.0] * message.num_joints
    message.torque = [0.0] * message.num_joints
    message.imu_orientation.w = 1.0
    message.imu_linear_acceleration.z = 9.81
    half_weight_n = 0.5 * description.total_mass_kg * 9.81
    message.left_ankle_wrench.force.z = -half_weight_n
    message.right_ankle_wrench.force.z = -half_weight_n
    return message
