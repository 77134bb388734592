"""The controller's pinocchio model: Jacobians, drifts and momentum against finite differences."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from robot.control.wholebody.contact_basis import (
    contact_force_map,
    friction_basis,
    sole_wrench_basis,
)
from robot.control.wholebody.whole_body_model import (
    GRAVITY_M_PER_S2,
    TASK_FRAMES,
    WholeBodyModel,
)
from robot.model.robot_description import SIDES, RobotDescription

_STEP = 1e-6


@pytest.fixture(scope="module")
def model(description: RobotDescription) -> WholeBodyModel:
    return WholeBodyModel(description)


@pytest.fixture(scope="module")
def state(model: WholeBodyModel, standing_q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A configuration off the standing one, turned and bent, and a velocity of everything."""
    rng = np.random.default_rng(11)
    offset = 0.2 * rng.standard_normal(model.nv)
    offset[3:6] = [0.1, -0.2, 0.7]
    q = pin.integrate(model.model, standing_q, offset)
    v = rng.standard_normal(model.nv)
    v[:6] = [0.3, -0.2, 0.1, 0.5, -0.4, 0.8]
    return q, v


def _at(model: WholeBodyModel, q: np.ndarray, v: np.ndarray, t: float) -> None:
    # constant v along the exponential map: zero generalized acceleration
    model.update(pin.integrate(model.model, q, t * v), v)


def _rotation_rate(before: pin.SE3, after: pin.SE3, step_s: float) -> np.ndarray:
    return np.asarray(pin.log3(after.rotation @ before.rotation.T)) / step_s


@pytest.mark.parametrize("frame", sorted(TASK_FRAMES))
def test_the_frame_jacobian_maps_v_to_the_motion_of_the_frame(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray], frame: str
) -> None:
    q, v = state
    _at(model, q, v, -_STEP)
    before = model.pose(frame)
    _at(model, q, v, _STEP)
    after = model.pose(frame)
    model.update(q, v)
    twist = model.jacobian(frame) @ v
    np.testing.assert_allclose(
        twist[:3], (after.translation - before.translation) / (2 * _STEP), atol=1e-6
    )
    np.testing.assert_allclose(twist[3:], _rotation_rate(before, after, 2 * _STEP), atol=1e-6)
    np.testing.assert_allclose(model.velocity(frame), twist, atol=1e-12)
    assert np.linalg.norm(twist) > 0.1


@pytest.mark.parametrize("frame", sorted(TASK_FRAMES))
def test_the_drift_is_the_rate_of_the_jacobian_times_v(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray], frame: str
) -> None:
    q, v = state
    _at(model, q, v, -_STEP)
    before = model.jacobian(frame) @ v
    _at(model, q, v, _STEP)
    after = model.jacobian(frame) @ v
    model.update(q, v)
    drift = model.drift(frame)
    np.testing.assert_allclose(drift, (after - before) / (2 * _STEP), atol=1e-5)
    assert np.linalg.norm(drift) > 0.1


def test_the_centroidal_matrix_times_v_is_the_centroidal_momentum(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray]
) -> None:
    q, v = state
    model.update(q, v)
    np.testing.assert_allclose(model.centroidal_matrix @ v, model.centroidal_momentum, atol=1e-9)
    assert np.linalg.norm(model.centroidal_momentum[3:]) > 0.1


def test_the_linear_momentum_is_the_mass_times_the_com_velocity(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray]
) -> None:
    q, v = state
    _at(model, q, v, -_STEP)
    before = model.com_position_m
    _at(model, q, v, _STEP)
    after = model.com_position_m
    model.update(q, v)
    com_velocity = (after - before) / (2 * _STEP)
    np.testing.assert_allclose(model.com_velocity_m_per_s, com_velocity, atol=1e-6)
    np.testing.assert_allclose(
        model.centroidal_momentum[:3], model.total_mass_kg * com_velocity, atol=1e-4
    )


def test_the_centroidal_drift_is_the_rate_of_the_momentum_at_zero_acceleration(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray]
) -> None:
    q, v = state
    _at(model, q, v, -_STEP)
    before = model.centroidal_matrix @ v
    _at(model, q, v, _STEP)
    after = model.centroidal_matrix @ v
    model.update(q, v)
    drift = model.centroidal_drift.copy()
    np.testing.assert_allclose(drift, (after - before) / (2 * _STEP), atol=1e-4)
    assert np.linalg.norm(drift) > 1.0


def test_momentum_read_after_one_update_is_not_changed_by_the_next(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray]
) -> None:
    q, v = state
    model.update(q, v)
    momentum, drift = model.centroidal_momentum, model.centroidal_drift
    expected_momentum, expected_drift = momentum.copy(), drift.copy()
    model.update(q, 2.0 * v)
    np.testing.assert_array_equal(momentum, expected_momentum)
    np.testing.assert_array_equal(drift, expected_drift)


def test_the_mass_matrix_and_nonlinear_terms_give_the_inverse_dynamics(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray]
) -> None:
    q, v = state
    model.update(q, v)
    np.testing.assert_allclose(model.mass_matrix, model.mass_matrix.T)
    assert np.linalg.eigvalsh(model.mass_matrix).min() > 0.0
    # M a + h is the inverse dynamics pinocchio's RNEA computes without forming M
    acceleration = np.random.default_rng(5).standard_normal(model.nv)
    torques = pin.rnea(model.model, model.model.createData(), q, v, acceleration)
    np.testing.assert_allclose(
        model.mass_matrix @ acceleration + model.nonlinear_effects, torques, atol=1e-9
    )


def test_at_rest_upright_the_base_rows_carry_the_weight(
    description: RobotDescription, standing_q: np.ndarray
) -> None:
    model = WholeBodyModel(description)
    model.update(standing_q, np.zeros(model.nv))
    weight_n = model.total_mass_kg * GRAVITY_M_PER_S2
    np.testing.assert_allclose(model.nonlinear_effects[:3], [0.0, 0.0, weight_n], atol=1e-9)
    assert model.total_mass_kg == pytest.approx(description.total_mass_kg, rel=1e-9)
    np.testing.assert_allclose(model.centroidal_drift, 0.0, atol=1e-12)


@pytest.mark.parametrize("side", SIDES)
def test_the_contact_points_are_the_four_sole_corners(
    model: WholeBodyModel,
    state: tuple[np.ndarray, np.ndarray],
    description: RobotDescription,
    side: str,
) -> None:
    q, v = state
    model.update(q, v)
    positions, jacobian = model.contact_points(side)
    assert positions.shape == (4, 3)
    assert jacobian.shape == (12, model.nv)
    # the MJCF's corner sites, placed by MuJoCo at the same configuration
    mj_model = mujoco.MjModel.from_xml_path(str(description.model_path))
    mj_data = mujoco.MjData(mj_model)
    mj_data.qpos[:3] = q[:3]
    mj_data.qpos[3:7] = [q[6], q[3], q[4], q[5]]  # MuJoCo's quaternion is w x y z
    mj_data.qpos[7:] = q[7:]
    mujoco.mj_kinematics(mj_model, mj_data)
    for position, site in zip(positions, description.sole_contact_sites[side]):
        np.testing.assert_allclose(position, mj_data.site(site).xpos, atol=1e-9)
    # in the sole frame: a 0.24 m x 0.10 m rectangle in the sole plane
    sole = model.pose(f"{side.lower()}_sole")
    local = (positions - sole.translation) @ sole.rotation
    np.testing.assert_allclose(local[:, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(
        local[:, :2], [[0.12, 0.05], [0.12, -0.05], [-0.12, 0.05], [-0.12, -0.05]], atol=1e-12
    )


@pytest.mark.parametrize("side", SIDES)
def test_the_contact_jacobian_maps_v_to_the_corner_velocities(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray], side: str
) -> None:
    q, v = state
    _at(model, q, v, -_STEP)
    before = model.contact_points(side)[0]
    _at(model, q, v, _STEP)
    after = model.contact_points(side)[0]
    model.update(q, v)
    _, jacobian = model.contact_points(side)
    np.testing.assert_allclose(
        jacobian @ v, ((after - before) / (2 * _STEP)).reshape(-1), atol=1e-6
    )


@pytest.mark.parametrize("side", SIDES)
def test_the_corner_positions_from_the_sole_pose_are_the_corner_sites(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray], side: str
) -> None:
    q, v = state
    model.update(q, v)
    positions, _ = model.contact_points(side)
    np.testing.assert_allclose(model.corner_positions(side), positions, atol=1e-12)


@pytest.mark.parametrize("side", SIDES)
def test_the_force_map_from_the_sole_wrench_basis_is_the_corner_jacobians_times_the_basis(
    model: WholeBodyModel, state: tuple[np.ndarray, np.ndarray], side: str
) -> None:
    q, v = state
    model.update(q, v)
    _, jacobian = model.contact_points(side)
    rotation = model.pose(f"{side.lower()}_sole").rotation
    expected = contact_force_map(jacobian, friction_basis(rotation, 0.7))
    wrenches = sole_wrench_basis(model.corners_in_sole[side], 0.7)
    force_map = model.contact_force_map(side, wrenches)
    assert force_map.shape == (model.nv, 16)
    np.testing.assert_allclose(force_map, expected, atol=1e-12)
