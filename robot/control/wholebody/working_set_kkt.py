"""The optimality (KKT) system of the momentum QP with a guessed set of active bounds, verified.

Most ticks the bounds that hold with equality are those of the tick before. With that guess the
QP is an equality-constrained least-squares problem: the six floating-base rows plus one row
``x_i = bound`` per guessed bound. Its KKT system is solved through the Schur complement of the
Hessian, whose only dense block is the joint-acceleration one (the contact multipliers have a
diagonal block and no coupling, ``QpProblem.dense_size``), so one Cholesky factorization of that
block serves every guess of the tick. The answer is returned only when it meets every bound and
every guessed bound's multiplier has the right sign: for a strictly convex QP those conditions
make it the unique minimizer, the one any exact solver finds. Otherwise the guess is corrected
(bounds broken join, bounds pulling the wrong way leave) a few times before giving up.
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


class _Factored(NamedTuple):
    # H = blockdiag(R^T R, diag(d)); solves with H of one tick
    dense_size: int
    factor: FloatArray
    diagonal: FloatArray


def _factor(problem: QpProblem) -> _Factored | None:
    k = problem.dense_size
    if k is None:
        return None
    hessian = problem.hessian
    factor, info = lapack.dpotrf(hessian[:k, :k], lower=0, clean=1)
    diagonal = hessian.diagonal()[k:]
    if info != 0 or not np.all(diagonal > 0.0):
        return None
    return _Factored(k, factor, diagonal)


def _solve_hessian(factored: _Factored, right: FloatArray) -> FloatArray:
    # H^-1 times right's columns (or one vector)
    k = factored.dense_size
    out = np.empty_like(right)
    out[:k] = lapack.dpotrs(factored.factor, right[:k], lower=0)[0]
    diagonal = factored.diagonal if right.ndim == 1 else factored.diagonal[:, np.newaxis]
    out[k:] = right[k:] / diagonal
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
    factored = _factor(problem)
    if factored is None:
        return None
    equality = problem.equality_matrix
    m = equality.shape[0]
    gradient = problem.gradient
    # H^-1 of the equality rows and of the gradient, shared by every guess
    solved = _solve_hessian(factored, np.column_stack([equality.T, gradient]))
    equality_solved, unconstrained = solved[:, :m], solved[:, m]
    schur_equality = equality @ equality_solved
    target_equality = problem.equality_vector + equality @ unconstrained
    sign, variable, value = rows
    curvature = problem.hessian.diagonal()[variable]
    working = guess.copy()
    for guesses in range(1, MAX_GUESSES + 1):
        solution, multipliers = _solve_guess(
            factored,
            equality,
            equality_solved,
            schur_equality,
            target_equality,
            unconstrained,
            rows,
            working,
        )
        if solution is None:
            return None
        slack = sign * solution[variable] - value
        broken = ~working & (slack < -tolerance)
        pulling = np.zeros_like(working)
        pulling[working] = multipliers < -tolerance * curvature[working]
        if not broken.any() and not pulling.any():
            return VerifiedSolution(solution, working, guesses)
        working = (working & ~pulling) | broken
    return None


def _solve_guess(
    factored: _Factored,
    equality: FloatArray,
    equality_solved: FloatArray,
    schur_equality: FloatArray,
    target_equality: FloatArray,
    unconstrained: FloatArray,
    rows: BoundRows,
    working: BoolArray,
) -> tuple[FloatArray | None, FloatArray]:
    # KKT of min 1/2 x'Hx + g'x s.t. A x = b: x = H^-1 (A' lambda - g), (A H^-1 A') lambda =
    # b + A H^-1 g; A is the equality rows, then sign e_i' of each working bound
    sign, variable = rows.sign[working], rows.variable[working]
    m, w = equality.shape[0], len(variable)
    selector = np.zeros((len(unconstrained), w))
    selector[variable, np.arange(w)] = sign
    bound_solved = _solve_hessian(factored, selector)
    schur = np.empty((m + w, m + w))
    schur[:m, :m] = schur_equality
    schur[:m, m:] = equality @ bound_solved
    schur[m:, :m] = schur[:m, m:].T
    schur[m:, m:] = sign[:, np.newaxis] * bound_solved[variable]
    target = np.concatenate([target_equality, rows.value[working] + sign * unconstrained[variable]])
    factor, info = lapack.dpotrf(schur, lower=0, clean=1)
    if info != 0:
        return None, np.zeros(0)
    multipliers = lapack.dpotrs(factor, target, lower=0)[0]
    solution = equality_solved @ multipliers[:m] + bound_solved @ multipliers[m:] - unconstrained
    return solution, multipliers[m:]


__all__ = ["BoundRows", "VerifiedSolution", "bound_rows", "solve_with_working_set"]
