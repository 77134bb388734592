"""Friction-cone basis vectors and the generalized forces they map to."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from scipy.linalg import block_diag

from robot.control.wholebody.contact_basis import (
    BASIS_PER_POINT,
    contact_force_map,
    friction_basis,
    sole_wrench_basis,
)

_ROTATIONS = [
    np.eye(3),
    pin.utils.rpyToMatrix(0.1, -0.2, 1.3),
    pin.utils.rpyToMatrix(-0.4, 0.3, -2.0),
]


@pytest.mark.parametrize("rotation", _ROTATIONS)
@pytest.mark.parametrize("mu", [0.3, 0.6, 1.0])
def test_each_basis_vector_is_a_unit_force_on_the_friction_cone(
    rotation: np.ndarray, mu: float
) -> None:
    basis = friction_basis(rotation, mu)
    assert basis.shape == (3, BASIS_PER_POINT)
    np.testing.assert_allclose(np.linalg.norm(basis, axis=0), 1.0, atol=1e-12)
    normal = rotation[:, 2]
    normal_part = normal @ basis
    tangential_part = np.linalg.norm(basis - np.outer(normal, normal_part), axis=0)
    assert np.all(normal_part > 0.0)
    # inside the cone, on its surface: the pyramid's edges touch it
    assert np.all(tangential_part <= mu * normal_part + 1e-12)
    np.testing.assert_allclose(tangential_part, mu * normal_part, atol=1e-12)


@pytest.mark.parametrize("rotation", _ROTATIONS)
def test_the_basis_pushes_along_both_sole_axes_both_ways(rotation: np.ndarray) -> None:
    basis = friction_basis(rotation, 0.5)
    in_sole = rotation.T @ basis
    directions = np.sign(np.round(in_sole[:2], 9)).T
    assert {tuple(d) for d in directions} == {(1, 0), (-1, 0), (0, 1), (0, -1)}
    # equal multipliers make a pure normal force
    total = basis.sum(axis=1)
    np.testing.assert_allclose(total / np.linalg.norm(total), rotation[:, 2], atol=1e-12)


def test_frictionless_contact_pushes_only_along_the_normal() -> None:
    rotation = _ROTATIONS[1]
    basis = friction_basis(rotation, 0.0)
    np.testing.assert_allclose(basis, np.tile(rotation[:, 2:3], (1, 4)), atol=1e-15)


def test_the_angle_to_the_normal_is_the_friction_angle() -> None:
    basis = friction_basis(np.eye(3), 0.6)
    np.testing.assert_allclose(np.arccos(basis[2]), math.atan(0.6), atol=1e-12)


@pytest.mark.parametrize("points", [1, 4])
def test_the_force_map_is_the_jacobian_transpose_times_the_block_basis(points: int) -> None:
    rng = np.random.default_rng(7)
    nv = 11
    jacobian = rng.standard_normal((3 * points, nv))
    basis = friction_basis(_ROTATIONS[2], 0.7)
    expected = jacobian.T @ block_diag(*([basis] * points))
    force_map = contact_force_map(jacobian, basis)
    assert force_map.shape == (nv, BASIS_PER_POINT * points)
    np.testing.assert_allclose(force_map, expected, atol=1e-12)


def test_force_map_columns_follow_points_then_basis_vectors() -> None:
    # rho index 4 p + b is point p's basis vector b
    jacobian = np.zeros((6, 5))
    jacobian[3:6, 2] = [0.0, 0.0, 1.0]  # point 1 moves generalized coordinate 2 along z
    basis = friction_basis(np.eye(3), 0.5)
    force_map = contact_force_map(jacobian, basis)
    np.testing.assert_array_equal(force_map[:, :4], 0.0)
    np.testing.assert_allclose(force_map[2, 4:], basis[2])


def test_the_sole_wrench_basis_is_each_corners_force_and_its_moment_about_the_origin() -> None:
    corners = np.array([[0.12, 0.05, 0.0], [-0.12, -0.05, 0.01]])
    wrenches = sole_wrench_basis(corners, 0.5)
    basis = friction_basis(np.eye(3), 0.5)
    assert wrenches.shape == (6, 2 * BASIS_PER_POINT)
    for p, corner in enumerate(corners):
        for b in range(BASIS_PER_POINT):
            column = wrenches[:, BASIS_PER_POINT * p + b]
            np.testing.assert_allclose(column[:3], basis[:, b], atol=1e-15)
            np.testing.assert_allclose(column[3:], np.cross(corner, basis[:, b]), atol=1e-15)
