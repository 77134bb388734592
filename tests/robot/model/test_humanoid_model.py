"""Tests of the humanoid MJCF: loads in MuJoCo and pinocchio, agrees between them, stands."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from robot.model.robot_description import HUMANOID_MJCF_PATH, load_robot_description
from robot.model.worlds import build_world


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(HUMANOID_MJCF_PATH))


def test_mass_is_between_60_and_90_kg(model: mujoco.MjModel) -> None:
    assert 60.0 <= model.body_subtreemass[0] <= 90.0


def test_height_is_between_1_6_and_1_8_m(model: mujoco.MjModel) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    head = model.geom("head_geom")
    top_m = data.geom_xpos[head.id][2] + head.size[0]
    sole_m = data.site_xpos[model.site("left_sole").id][2]
    assert 1.6 <= top_m - sole_m <= 1.8


def test_every_joint_but_the_base_has_a_range(model: mujoco.MjModel) -> None:
    for i in range(model.njnt):
        if model.jnt_type[i] == mujoco.mjtJoint.mjJNT_FREE:
            continue
        assert model.jnt_limited[i], model.joint(i).name
        assert model.jnt_range[i, 0] < model.jnt_range[i, 1], model.joint(i).name


def test_every_actuator_is_a_force_limited_motor(model: mujoco.MjModel) -> None:
    for i in range(model.nu):
        assert model.actuator_forcelimited[i] and model.actuator_ctrllimited[i]
        assert model.actuator_forcerange[i, 0] == -model.actuator_forcerange[i, 1] < 0.0
        assert model.actuator_dyntype[i] == mujoco.mjtDyn.mjDYN_NONE


def test_torque_limits_follow_the_joint_groups(model: mujoco.MjModel) -> None:
    def limit(joint: str) -> float:
        return float(model.actuator(f"{joint}_motor").forcerange[1])

    assert all(150.0 <= limit(f"left_{j}") <= 300.0 for j in ("hip_pitch", "knee", "ankle_roll"))
    assert all(40.0 <= limit(f"right_{j}") <= 80.0 for j in ("shoulder_pitch", "wrist_roll"))
    assert limit("neck_yaw") == limit("neck_pitch") == 10.0


def test_sensors_cameras_and_sites_exist(model: mujoco.MjModel) -> None:
    expected = {
        "imu_orientation": mujoco.mjtSensor.mjSENS_FRAMEQUAT,
        "imu_angular_velocity": mujoco.mjtSensor.mjSENS_GYRO,
        "imu_linear_acceleration": mujoco.mjtSensor.mjSENS_ACCELEROMETER,
    }
    for place in ("left_ankle", "right_ankle", "left_wrist", "right_wrist"):
        expected[f"{place}_force"] = mujoco.mjtSensor.mjSENS_FORCE
        expected[f"{place}_torque"] = mujoco.mjtSensor.mjSENS_TORQUE
    for name, sensor_type in expected.items():
        assert model.sensor(name).type[0] == sensor_type, name
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_camlight(model, data)
    left = data.cam_xpos[model.camera("head_left_color").id]
    right = data.cam_xpos[model.camera("head_right_color").id]
    depth = data.cam_xpos[model.camera("head_depth").id]
    assert np.linalg.norm(left - right) == pytest.approx(0.05)
    np.testing.assert_allclose(depth, (left + right) / 2)
    # MuJoCo cameras look along their -z: forward is +x in the world at the zero posture
    view = -data.cam_xmat[model.camera("head_depth").id].reshape(3, 3)[:, 2]
    np.testing.assert_allclose(view, [1.0, 0.0, 0.0], atol=1e-9)


def test_pinocchio_loads_the_same_joints_with_a_free_flyer_base() -> None:
    description = load_robot_description()
    pin_model = pin.buildModelFromMJCF(str(HUMANOID_MJCF_PATH))
    assert len(pin.buildModelsFromMJCF(str(HUMANOID_MJCF_PATH))) == 4
    assert pin_model.names[1] == description.floating_base_joint
    assert pin_model.joints[1].shortname() == "JointModelFreeFlyer"
    assert tuple(pin_model.names[2:]) == description.joint_names
    mass_kg = sum(inertia.mass for inertia in pin_model.inertias)
    assert mass_kg == pytest.approx(description.total_mass_kg, rel=1e-9)


def test_pinocchio_effort_limits_match_the_motors(model: mujoco.MjModel) -> None:
    pin_model = pin.buildModelFromMJCF(str(HUMANOID_MJCF_PATH))
    for i in range(model.nu):
        joint = model.joint(model.actuator_trnid[i, 0]).name
        v_index = pin_model.joints[pin_model.getJointId(joint)].idx_v
        assert pin_model.effortLimit[v_index] == model.actuator_forcerange[i, 1]


def test_mujoco_and_pinocchio_agree_on_com_frames_and_mass_matrix(model: mujoco.MjModel) -> None:
    description = load_robot_description()
    pin_model = pin.buildModelFromMJCF(str(HUMANOID_MJCF_PATH))
    pin_data = pin_model.createData()
    data = mujoco.MjData(model)
    rng = np.random.default_rng(7)
    for _ in range(3):
        quat_wxyz = rng.normal(size=4)
        quat_wxyz /= np.linalg.norm(quat_wxyz)
        joints = rng.uniform(description.position_lower, description.position_upper)
        data.qpos[:3] = rng.uniform(-1.0, 1.0, size=3)
        data.qpos[3:7] = quat_wxyz
        data.qpos[7:] = joints
        mujoco.mj_forward(model, data)
        q = np.concatenate([data.qpos[:3], quat_wxyz[[1, 2, 3, 0]], joints])
        pin.forwardKinematics(pin_model, pin_data, q)
        pin.updateFramePlacements(pin_model, pin_data)
        com = pin.centerOfMass(pin_model, pin_data, q)
        np.testing.assert_allclose(com, data.subtree_com[model.body("pelvis").id], atol=1e-9)
        for site in ("left_sole", "right_sole", "head_camera", "imu"):
            placement = pin_data.oMf[pin_model.getFrameId(site)]
            np.testing.assert_allclose(
                placement.translation, data.site_xpos[model.site(site).id], atol=1e-9
            )
            np.testing.assert_allclose(
                placement.rotation, data.site_xmat[model.site(site).id].reshape(3, 3), atol=1e-9
            )
        mass_pin = pin.crba(pin_model, pin_data, q)
        mass_pin = np.triu(mass_pin) + np.triu(mass_pin, 1).T
        mass_mj = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, mass_mj)
        # MuJoCo's free-joint linear velocity is in the world, pinocchio's in the pelvis frame
        to_world = np.eye(model.nv)
        to_world[:3, :3] = data.xmat[model.body("pelvis").id].reshape(3, 3)
        np.testing.assert_allclose(to_world.T @ mass_mj @ to_world, mass_pin, atol=1e-6)


def test_nominal_posture_stands_on_both_feet_under_joint_pd() -> None:
    description = load_robot_description()
    model = mujoco.MjModel.from_xml_string(build_world("flat"))
    data = mujoco.MjData(model)
    joints = [model.joint(j) for j in description.actuator_joint_names]
    q_index = np.array([j.qposadr[0] for j in joints])
    v_index = np.array([j.dofadr[0] for j in joints])
    target = description.standing_posture[
        [description.joint_index(j) for j in description.actuator_joint_names]
    ]
    data.qpos[q_index] = target
    data.qpos[2] = description.standing_pelvis_height_m + 0.002
    limits = description.effort_limits
    # stiff on the legs and spine, soft on the small joints so the fingers do not chatter
    kp = np.where(limits > 100.0, 2000.0, np.where(limits > 20.0, 300.0, 5.0))
    kd = 0.05 * kp
    for _ in range(500):
        error = target - data.qpos[q_index]
        data.ctrl[:] = np.clip(kp * error - kd * data.qvel[v_index], -limits, limits)
        mujoco.mj_step(model, data)
    assert data.qpos[2] > 0.85
    touching = {model.geom(c.geom2).name for c in data.contact[: data.ncon]}
    touching |= {model.geom(c.geom1).name for c in data.contact[: data.ncon]}
    for side in ("left", "right"):
        corners = {
            f"{side}_sole_{c}" for c in ("front_left", "front_right", "back_left", "back_right")
        }
        assert corners <= touching
    weight_n = model.body_subtreemass[model.body("pelvis").id] * 9.81
    ankle_z_n = data.sensor("left_ankle_force").data[2] + data.sensor("right_ankle_force").data[2]
    assert abs(ankle_z_n) == pytest.approx(weight_n, rel=0.1)
