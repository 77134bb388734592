"""Friction-cone basis vectors of point contacts: four per point, their multipliers rho >= 0."""

from __future__ import annotations

import functools

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

BASIS_PER_POINT = 4


def friction_basis(rotation_in_world: FloatArray, friction_coefficient: float) -> FloatArray:
    """The 3 x 4 unit forces spanning an inner pyramid of the friction cone of a sole.

    Args:
        rotation_in_world: the sole's orientation; its z axis is the contact normal.
        friction_coefficient: Coulomb friction, already reduced by any safety margin [-].
    """
    return np.asarray(rotation_in_world @ _local_basis(friction_coefficient), dtype=float)


@functools.lru_cache(maxsize=8)
def _local_basis(friction_coefficient: float) -> FloatArray:
    # in the sole frame: the normal z tilted towards +x, -x, +y and -y
    mu = friction_coefficient
    basis = np.array([[mu, -mu, 0.0, 0.0], [0.0, 0.0, mu, -mu], [1.0, 1.0, 1.0, 1.0]])
    basis /= np.linalg.norm(basis, axis=0)
    basis.setflags(write=False)
    return basis


def contact_force_map(jacobian: FloatArray, basis: FloatArray) -> FloatArray:
    """``J^T B`` of the points of one contact: nv x (4 points) generalized forces per rho.

    Args:
        jacobian: stacked 3 x nv linear Jacobians of the points (3 p x nv).
        basis: the 3 x 4 basis, the same for every point of the contact.
    """
    points = jacobian.shape[0] // 3
    per_point = jacobian.reshape(points, 3, -1)
    return np.einsum("pkv,kb->vpb", per_point, basis).reshape(jacobian.shape[1], -1)


def sole_wrench_basis(corners_in_sole: FloatArray, friction_coefficient: float) -> FloatArray:
    """The 6 x 4p wrenches, at the sole origin and in sole axes, of a foot's multipliers.

    Column ``4 p + b`` is corner p's basis vector b: its force, then its moment
    ``corner x force``, so that ``J_sole^T R W`` is ``contact_force_map`` of the corners.

    Args:
        corners_in_sole: p x 3 corner positions in the sole frame [m].
        friction_coefficient: Coulomb friction, already reduced by any safety margin [-].
    """
    basis = _local_basis(friction_coefficient)
    points = len(corners_in_sole)
    forces = np.tile(basis, (1, points))
    arms = np.repeat(np.asarray(corners_in_sole, dtype=float), BASIS_PER_POINT, axis=0).T
    return np.concatenate([forces, np.cross(arms, forces, axis=0)])
