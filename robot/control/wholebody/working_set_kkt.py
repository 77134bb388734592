"""The optimality (KKT) system of the momentum QP with a guessed set of active bounds, verified.

Most ticks the bounds that hold with equality are those of the tick before. With that guess the
QP is an equality-constrained least-squares problem: the six floating-base rows plus one row
``x_i = bound`` per guessed bound. Its KKT system is solved through the Schur complement of the
Hessian, whose only dense block is the joint-acceleration one (the contact multipliers have a
diagonal block and no coupling, ``QpProblem.dense_size``), so one Cholesky factorization of that
block serves every guess of the tick. The answer is returned only when it meets every bound and
every guessed bound's multiplier has the right sign: for a strictly convex QP those conditions
make it the unique minimizer, the one any exact solver finds (the equality rows are checked
too, against a solve spoiled by rounding). Otherwise the guess is corrected (bounds broken
join, bounds pulling the wrong way leave) a few times before giving up.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import numpy.typing as npt
from scipy.linalg import lapack

from robot.control.wholebody.momentum_qp import QpProblem

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

# guesses tried before the caller's general solver takes over
MAX_GUESSES = 6
# how far the equality rows of an answer may miss, relative to their right-hand side [-]
EQUALITY_TOLERANCE = 1e-10


class BoundRows(NamedTuple):
    """The finite bounds of a problem as one-sided rows ``sign * x[variable] >= value``.

    Attributes:
        sign: +1 for a lower bound, -1 for an upper one.
        variable: the variable each row bounds.
        value: the bound, times the sign.
    """

    sign: FloatArray
    variable: npt.NDArray[np.int64]
    value: FloatArray


class VerifiedSolution(NamedTuple):
    """The minimizer and the bounds held at it.

    Attributes:
        solution: x.
        active: per bound row, whether the verified working set holds it with equality (a bound
            met exactly with no force behind it may be outside).
        guesses: how many working sets were tried.
    """

    solution: FloatArray
    active: BoolArray
    guesses: int


def bound_rows(lower: FloatArray, upper: FloatArray) -> BoundRows:
    """Every finite bound of ``lower <= x <= upper``: the lower ones, then the upper ones."""
    n = len(lower)
    value = np.concatenate([lower, -upper])
    finite = np.isfinite(value)
    sign = np.concatenate([np.ones(n), -np.ones(n)])[finite]
    variable = np.concatenate([np.arange(n), np.arange(n)])[finite]
    return BoundRows(sign, variable, value[finite])


class _System(NamedTuple):
    # what every guess of one tick shares: H^-1 of the equality rows and of the gradient
    factor: FloatArray  # R of the dense block R^T R
    diagonal: FloatArray  # the diagonal block, as a column
    equality_solved: FloatArray
    unconstrained: FloatArray
    schur: FloatArray  # A H^-1 A' of the equality rows
    target: FloatArray  # b + A H^-1 g of the equality rows


def _solve_hessian(
    factor: FloatArray, diagonal: FloatArray, right: FloatArray, out: FloatArray | None = None
) -> FloatArray:
    # H^-1 times the columns of right, H = blockdiag(R^T R, diag(diagonal))
    k = len(factor)
    if out is None:
        out = np.empty_like(right)
    out[:k] = lapack.dpotrs(factor, right[:k], lower=0)[0]
    np.divide(right[k:], diagonal, out=out[k:])
    return out


def solve_with_working_set(
    problem: QpProblem,
    rows: BoundRows,
    guess: BoolArray,
    tolerance: float,
) -> VerifiedSolution | None:
    """The minimizer of ``problem``, starting from the guess of which bound rows are active.

    Args:
        problem: the QP; it needs ``dense_size`` (else None is returned).
        rows: its finite bounds (``bound_rows``).
        guess: per row, whether it is taken as active.
        tolerance: how far a bound may be broken, and how far a multiplier may be below zero
            (scaled by its variable's Hessian diagonal: the distance the variable would move if
            that bound were let go) [-].

    Returns:
        The verified minimizer, or None when no guess could be verified (the problem may still
        have one: a general solver must decide).
    """
    k = problem.dense_size
    if k is None:
        return None
    hessian = problem.hessian
    factor, info = lapack.dpotrf(hessian[:k, :k], lower=0, clean=0)
    curvature = hessian.diagonal()
    diagonal = curvature[k:, np.newaxis]
    # written so that a NaN on the diagonal also refuses
    if info != 0 or not diagonal.min(initial=np.inf) > 0.0:
        return None
    equality, gradient = problem.equality_matrix, problem.gradient
    n, m = len(gradient), len(equality)
    sign, variable, value = rows
    working = guess
    chosen = np.flatnonzero(working)
    # one solve with H for the equality rows, the gradient and the first guess's bound rows
    right = np.zeros((n, m + 1 + len(chosen)))
    right[:, :m] = equality.T
    right[:, m] = gradient
    right[variable[chosen], m + 1 + np.arange(len(chosen))] = sign[chosen]
    solved = _solve_hessian(factor, diagonal, right, right)
    equality_solved, unconstrained = solved[:, :m], solved[:, m]
    shared = equality @ solved
    system = _System(
        factor,
        diagonal,
        equality_solved,
        unconstrained,
        shared[:, :m],
        problem.equality_vector + shared[:, m],
    )
    bound_solved, cross = solved[:, m + 1 :], shared[:, m + 1 :]
    limit = EQUALITY_TOLERANCE * max(1.0, float(np.abs(problem.equality_vector).max(initial=0.0)))
    for guesses in range(1, MAX_GUESSES + 1):
        if guesses > 1:
            selector = np.zeros((n, len(chosen)))
            selector[variable[chosen], np.arange(len(chosen))] = sign[chosen]
            bound_solved = _solve_hessian(factor, diagonal, selector, selector)
            cross = equality @ bound_solved
        solved_guess = _solve_guess(system, rows, chosen, bound_solved, cross)
        if solved_guess is None:
            return None
        solution, multipliers = solved_guess
        broken = sign * solution[variable] - value < -tolerance
        broken[chosen] = False
        pulling = multipliers < -tolerance * curvature[variable[chosen]]
        if not broken.any() and not pulling.any():
            # the solve itself is checked too: the equality rows must hold to rounding
            residual = np.abs(equality @ solution - problem.equality_vector).max(initial=0.0)
            if residual > limit:
                return None
            return VerifiedSolution(solution, working, guesses)
        working = working.copy()
        working[chosen[pulling]] = False
        working |= broken
        chosen = np.flatnonzero(working)
    return None


def _solve_guess(
    system: _System,
    rows: BoundRows,
    chosen: npt.NDArray[np.int64],
    bound_solved: FloatArray,
    cross: FloatArray,
) -> tuple[FloatArray, FloatArray] | None:
    # KKT of min 1/2 x'Hx + g'x s.t. A x = b: x = H^-1 (A' lambda - g), (A H^-1 A') lambda =
    # b + A H^-1 g; A is the equality rows, then sign e_i' of each chosen bound row; cross is
    # A_eq H^-1 of the chosen rows
    m, w = len(system.schur), len(chosen)
    if w == 0:
        schur, target = system.schur, system.target
    else:
        sign, variable = rows.sign[chosen], rows.variable[chosen]
        schur = np.empty((m + w, m + w))
        schur[:m, :m] = system.schur
        schur[:m, m:] = cross
        schur[m:, :m] = cross.T
        schur[m:, m:] = sign[:, np.newaxis] * bound_solved[variable]
        target = np.empty(m + w)
        target[:m] = system.target
        target[m:] = rows.value[chosen] + sign * system.unconstrained[variable]
    factor, info = lapack.dpotrf(schur, lower=0, clean=0)
    if info != 0:
        return None
    multipliers = lapack.dpotrs(factor, target, lower=0)[0]
    solution = system.equality_solved @ multipliers[:m] - system.unconstrained
    if w:
        solution += bound_solved @ multipliers[m:]
    return solution, multipliers[m:]


__all__ = ["BoundRows", "VerifiedSolution", "bound_rows", "solve_with_working_set"]
