"""Builds the momentum-based whole-body QP of one tick (Koolen et al. 2016) and reads its answer.

Decision variables ``x = [qdd, rho]``: the nv generalized accelerations, then four friction-cone
multipliers per contact point. The objective weighs the centroidal momentum rate error, the
motion tasks and a regularization; the constraints are the floating base's six rows of the
equations of motion, ``rho >= rho_min`` and the joint acceleration bounds.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from robot.control.wholebody.motion_task import JointTask, MotionTask

FloatArray = npt.NDArray[np.float64]


class QpProblem(NamedTuple):
    """``min 1/2 x'Hx + f'x`` s.t. ``A_eq x = b_eq`` and ``lower <= x <= upper``.

    Attributes:
        hessian: H, n x n, positive definite.
        gradient: f, n.
        equality_matrix: A_eq, 6 x n.
        equality_vector: b_eq, 6.
        lower: per-variable lower bounds (-inf for none).
        upper: per-variable upper bounds (+inf for none).
        dense_size: the variables after the first ``dense_size`` have a diagonal Hessian
            block and no Hessian coupling to any other; None when nothing is known.
    """

    hessian: FloatArray
    gradient: FloatArray
    equality_matrix: FloatArray
    equality_vector: FloatArray
    lower: FloatArray
    upper: FloatArray
    dense_size: int | None = None


class MomentumObjective(NamedTuple):
    """The desired centroidal momentum rate and its weights.

    Attributes:
        desired_rate: linear [N] then angular [N m] momentum rate about the CoM, world axes.
        weights: six non-negative weights [-].
    """

    desired_rate: FloatArray
    weights: FloatArray


class Regularization(NamedTuple):
    """Small weights that keep the Hessian positive definite.

    Attributes:
        joint_acceleration: on every qdd [-].
        rho: on every multiplier [-].
    """

    joint_acceleration: float = 1e-4
    rho: float = 1e-5


def build_qp(
    *,
    mass_matrix: FloatArray,
    nonlinear_effects: FloatArray,
    centroidal_matrix: FloatArray,
    centroidal_drift: FloatArray,
    contact_force_map: FloatArray,
    momentum: MomentumObjective,
    motion_tasks: Sequence[MotionTask],
    joint_tasks: Sequence[JointTask],
    regularization: Regularization,
    rho_min: float,
    joint_acceleration_lower: FloatArray,
    joint_acceleration_upper: FloatArray,
) -> QpProblem:
    """The QP of one tick, assembled with whole-array operations.

    Args:
        mass_matrix: M, nv x nv.
        nonlinear_effects: h = C v + g, nv.
        centroidal_matrix: A, 6 x nv, so that the centroidal momentum is A v.
        centroidal_drift: A-dot v, 6.
        contact_force_map: J_c^T B, nv x n_rho (zero columns when no contact).
        momentum: the desired momentum rate.
        motion_tasks: frame tasks.
        joint_tasks: joint-space tasks.
        regularization: the small weights.
        rho_min: lower bound of every multiplier [N].
        joint_acceleration_lower: per joint (nv - 6) [rad/s^2].
        joint_acceleration_upper: per joint (nv - 6) [rad/s^2].
    """
    nv = mass_matrix.shape[0]
    n_rho = contact_force_map.shape[1]
    n = nv + n_rho
    stacked = np.concatenate([centroidal_matrix, *(task.jacobian for task in motion_tasks)])
    target = np.concatenate(
        [momentum.desired_rate, *(task.desired_acceleration for task in motion_tasks)]
    )
    target -= np.concatenate([centroidal_drift, *(task.drift for task in motion_tasks)])
    weights = np.concatenate([momentum.weights, *(task.weights for task in motion_tasks)])
    weighted = stacked * weights[:, np.newaxis]
    hessian = np.zeros((n, n))
    np.matmul(weighted.T, stacked, out=hessian[:nv, :nv])
    gradient = np.zeros(n)
    np.matmul(target, weighted, out=gradient[:nv])
    np.negative(gradient[:nv], out=gradient[:nv])
    diagonal = np.full(n, regularization.rho)
    diagonal[:nv] = regularization.joint_acceleration
    # each joint task selects distinct joints, so plain fancy indexing adds correctly
    for task in joint_tasks:
        diagonal[task.indices] += task.weights
        gradient[task.indices] -= task.weights * task.desired_acceleration
    hessian.flat[:: n + 1] += diagonal
    # floating-base rows of M qdd + h = J_c^T B rho
    equality_matrix = np.empty((6, n))
    equality_matrix[:, :nv] = mass_matrix[:6]
    np.negative(contact_force_map[:6], out=equality_matrix[:, nv:])
    equality_vector = -nonlinear_effects[:6]
    lower = np.full(n, rho_min)
    upper = np.full(n, np.inf)
    lower[:6] = -np.inf
    lower[6:nv] = joint_acceleration_lower
    upper[6:nv] = joint_acceleration_upper
    return QpProblem(hessian, gradient, equality_matrix, equality_vector, lower, upper, nv)


def joint_torques(
    solution: FloatArray,
    mass_matrix: FloatArray,
    nonlinear_effects: FloatArray,
    contact_force_map: FloatArray,
) -> FloatArray:
    """Inverse dynamics: ``M qdd + h - J_c^T B rho``, the nv generalized forces of a solution."""
    nv = mass_matrix.shape[0]
    qdd, rho = solution[:nv], solution[nv:]
    return np.asarray(mass_matrix @ qdd + nonlinear_effects - contact_force_map @ rho, dtype=float)
