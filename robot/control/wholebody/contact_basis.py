"""Friction-cone basis vectors of point contacts: four per point, their multipliers rho >= 0."""

from __future__ import annotations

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
    normal = rotation_in_world[:, 2]
    tangents = (
        rotation_in_world[:, 0],
        -rotation_in_world[:, 0],
        rotation_in_world[:, 1],
        -rotation_in_world[:, 1],
    )
    basis = np.column_stack([normal + friction_coefficient * t for t in tangents])
    return np.asarray(basis / np.linalg.norm(basis, axis=0), dtype=float)


def contact_force_map(jacobian: FloatArray, basis: FloatArray) -> FloatArray:
    """``J^T B`` of the points of one contact: nv x (4 points) generalized forces per rho.

    Args:
        jacobian: stacked 3 x nv linear Jacobians of the points (3 p x nv).
        basis: the 3 x 4 basis, the same for every point of the contact.
    """
    points = jacobian.shape[0] // 3
    per_point = jacobian.reshape(points, 3, -1)
    return np.einsum("pkv,kb->vpb", per_point, basis).reshape(jacobian.shape[1], -1)
