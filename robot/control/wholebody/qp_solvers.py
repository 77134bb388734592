"""The QP solvers the controller can use: quadprog (default, exact) and OSQP (warm-started)."""

from __future__ import annotations

import abc
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import osqp
import quadprog
import scipy.sparse as sparse
from scipy.linalg import lapack

from robot.control.wholebody.controller_errors import QpFailedError
from robot.control.wholebody.momentum_qp import QpProblem
from robot.control.wholebody.working_set_kkt import (
    BoundRows,
    bound_rows,
    solve_with_working_set,
)

FloatArray = npt.NDArray[np.float64]


class QpSolver(abc.ABC):
    """Solves ``QpProblem``s; raises ``QpFailedError`` when there is no solution."""

    name: str = ""

    @abc.abstractmethod
    def solve(self, problem: QpProblem) -> FloatArray:
        """The minimizer of the problem."""


class _Reduced(NamedTuple):
    # x = T x_r + t after solving the equality rows for their first m variables
    transform: FloatArray
    offset: FloatArray
    inverse_factor: FloatArray
    gradient: FloatArray


class QuadprogSolver(QpSolver):
    """Goldfarb-Idnani dual active set (quadprog): exact, needs a positive definite Hessian.

    A tick first tries the bounds that were active on the tick before: the KKT system of that
    working set is solved directly and the answer is kept only once it meets every bound and
    every multiplier has the right sign (``working_set_kkt``), which for this strictly convex
    problem makes it the minimizer quadprog would return. When no working set is verified that
    way, quadprog solves it: the equality rows are solved for their first variables (the
    floating base's accelerations, under the base's invertible inertia), which leaves quadprog a
    smaller problem with no equality rows; its Hessian is factored here with LAPACK, much faster
    than quadprog's own factorization. Finite bounds become one-sided inequality rows; quadprog
    first gets only the rows of the working set; if the answer breaks any other bound, those
    join and it solves again.

    Attributes:
        direct_solves: solves answered by a verified working set.
        quadprog_solves: solves quadprog answered.

    Args:
        tolerance: how far past a bound a kept-out bound may be before it joins [-].
    """

    name = "quadprog"

    def __init__(self, tolerance: float = 1e-9) -> None:
        self.tolerance = tolerance
        self.direct_solves = 0
        self.quadprog_solves = 0
        self._working: npt.NDArray[np.bool_] | None = None
        self._finite: npt.NDArray[np.bool_] | None = None
        self._rows = BoundRows(np.zeros(0), np.zeros(0, dtype=np.int64), np.zeros(0))

    def solve(self, problem: QpProblem) -> FloatArray:
        """The exact minimizer."""
        # rows of the bounds: +x >= lower, -x >= -upper, for every finite one
        value = np.concatenate([problem.lower, -problem.upper])
        finite = np.isfinite(value)
        known = self._finite
        if known is None or len(finite) != len(known) or (finite != known).any():
            self._finite = finite
            self._rows = bound_rows(problem.lower, problem.upper)
            self._working = None
        rows = self._rows = BoundRows(self._rows.sign, self._rows.variable, value[finite])
        working = self._working
        if working is None:
            working = np.zeros(len(rows.value), dtype=bool)
        verified = solve_with_working_set(problem, rows, working, self.tolerance)
        if verified is not None:
            self.direct_solves += 1
            self._working = verified.active
            return verified.solution
        self.quadprog_solves += 1
        return self._solve_quadprog(problem, rows, working)

    def _solve_quadprog(
        self, problem: QpProblem, rows: BoundRows, working: npt.NDArray[np.bool_]
    ) -> FloatArray:
        reduced = self._reduce(problem)
        sign, variable, value = rows
        for _ in range(4):
            solution = self._solve(reduced, sign[working], variable[working], value[working])
            slack = sign * solution[variable] - value
            violated = slack < -self.tolerance
            if not (violated & ~working).any():
                break
            working = working | violated
        else:
            working = np.ones(len(value), dtype=bool)
            solution = self._solve(reduced, sign, variable, value)
            slack = sign * solution[variable] - value
        # next tick starts from the bounds that are active now
        self._working = slack < 1e-6 * np.maximum(1.0, np.abs(value))
        return solution

    def _reduce(self, problem: QpProblem) -> _Reduced:
        hessian, gradient = problem.hessian, problem.gradient
        m, n = problem.equality_matrix.shape
        # A_p x_p + A_r x_r = b  gives  x_p = P x_r + t_p
        right = np.empty((m, n - m + 1))
        right[:, :-1] = problem.equality_matrix[:, m:]
        right[:, -1] = problem.equality_vector
        _, _, solved, info = lapack.dgesv(problem.equality_matrix[:, :m], right)
        if info != 0:
            self._working = None
            raise QpFailedError("quadprog: the equality rows are singular in their first columns")
        pivot_map, pivot_offset = -solved[:, :-1], solved[:, -1]
        coupling = hessian[:m, m:] + hessian[:m, :m] @ pivot_map
        reduced_hessian = hessian[m:, m:] + hessian[m:, :m] @ pivot_map + pivot_map.T @ coupling
        shifted = gradient + hessian[:, :m] @ pivot_offset
        reduced_gradient = shifted[m:] + pivot_map.T @ shifted[:m]
        # R^-1 (upper triangular) of H_r = R^T R, which quadprog takes in place of H_r
        factor, info = lapack.dpotrf(reduced_hessian, lower=0, clean=1)
        if info != 0:
            self._working = None
            raise QpFailedError("quadprog: the Hessian is not positive definite")
        inverse_factor = lapack.dtrtri(factor, lower=0)[0]
        transform = np.zeros((n, n - m))
        transform[:m] = pivot_map
        transform[m:].flat[:: n - m + 1] = 1.0
        offset = np.zeros(n)
        offset[:m] = pivot_offset
        return _Reduced(transform, offset, inverse_factor, reduced_gradient)

    def _solve(
        self,
        reduced: _Reduced,
        sign: FloatArray,
        variable: npt.NDArray[np.int64],
        value: FloatArray,
    ) -> FloatArray:
        # each bound row on x, written on x_r: sign T[i] x_r >= value - sign t[i]
        rows = sign[:, np.newaxis] * reduced.transform[variable]
        bounds = value - sign * reduced.offset[variable]
        if len(bounds) == 0:
            # quadprog needs at least one row: one that always holds
            rows, bounds = np.zeros((1, rows.shape[1])), np.array([-1.0])
        try:
            reduced_solution = quadprog.solve_qp(
                reduced.inverse_factor, -reduced.gradient, rows.T, bounds, 0, True
            )[0]
        except ValueError as error:
            self._working = None
            raise QpFailedError(f"quadprog: {error}") from error
        return np.asarray(reduced.transform @ reduced_solution + reduced.offset, dtype=float)


class _OsqpPattern(NamedTuple):
    # coordinates of the stored entries, in CSC order (by column, then row)
    size: int
    dense_size: int
    hessian_rows: npt.NDArray[np.int64]
    hessian_cols: npt.NDArray[np.int64]
    constraint_rows: npt.NDArray[np.int64]
    constraint_cols: npt.NDArray[np.int64]


def _pattern(n: int, m_eq: int, dense_size: int) -> _OsqpPattern:
    # the Hessian's dense upper triangle, then the diagonal of its uncoupled variables
    dense_rows, dense_cols = np.triu_indices(dense_size)
    hessian_rows = np.concatenate([dense_rows, np.arange(dense_size, n)])
    hessian_cols = np.concatenate([dense_cols, np.arange(dense_size, n)])
    # the equality rows are dense; the bounds are the identity below them
    eq_rows, eq_cols = np.indices((m_eq, n)).reshape(2, -1)
    constraint_rows = np.concatenate([eq_rows, m_eq + np.arange(n)])
    constraint_cols = np.concatenate([eq_cols, np.arange(n)])
    h_order = np.lexsort((hessian_rows, hessian_cols))
    c_order = np.lexsort((constraint_rows, constraint_cols))
    return _OsqpPattern(
        n,
        dense_size,
        hessian_rows[h_order],
        hessian_cols[h_order],
        constraint_rows[c_order],
        constraint_cols[c_order],
    )


class OsqpSolver(QpSolver):
    """ADMM (OSQP), warm-started from the previous tick while the problem keeps its size.

    The sparsity pattern is fixed per problem size (the Hessian's dense triangle and the
    diagonal of the variables ``QpProblem.dense_size`` says are uncoupled, dense equality rows,
    identity bounds), so a tick only updates values and the factorization is reused.

    Args:
        eps: absolute and relative tolerance [-].
        max_iter: iteration limit per solve.
    """

    name = "osqp"

    def __init__(self, eps: float = 1e-6, max_iter: int = 4000) -> None:
        self.eps = eps
        self.max_iter = max_iter
        self._solver: osqp.OSQP | None = None
        self._pattern: _OsqpPattern | None = None

    def solve(self, problem: QpProblem) -> FloatArray:
        """The minimizer within the tolerance."""
        n = problem.hessian.shape[0]
        constraints = np.vstack([problem.equality_matrix, np.eye(n)])
        lower = np.concatenate([problem.equality_vector, problem.lower])
        upper = np.concatenate([problem.equality_vector, problem.upper])
        if np.any(lower > upper):
            self._pattern = None
            raise QpFailedError("osqp: a lower bound is above its upper bound")
        try:
            return self._solve(problem, constraints, lower, upper)
        except ValueError as error:
            # OSQP's own data checks (its exception is a ValueError)
            self._pattern = None
            raise QpFailedError(f"osqp: {error}") from error

    def _solve(
        self, problem: QpProblem, constraints: FloatArray, lower: FloatArray, upper: FloatArray
    ) -> FloatArray:
        n = problem.hessian.shape[0]
        m_eq = problem.equality_matrix.shape[0]
        dense_size = n if problem.dense_size is None else problem.dense_size
        pattern = self._pattern
        if pattern is None or pattern.size != n or pattern.dense_size != dense_size:
            pattern = _pattern(n, m_eq, dense_size)
            self._solver = osqp.OSQP()
            self._solver.setup(
                P=sparse.csc_matrix(
                    (
                        problem.hessian[pattern.hessian_rows, pattern.hessian_cols],
                        (pattern.hessian_rows, pattern.hessian_cols),
                    ),
                    shape=(n, n),
                ),
                q=problem.gradient,
                A=sparse.csc_matrix(
                    (
                        constraints[pattern.constraint_rows, pattern.constraint_cols],
                        (pattern.constraint_rows, pattern.constraint_cols),
                    ),
                    shape=constraints.shape,
                ),
                l=lower,
                u=upper,
                eps_abs=self.eps,
                eps_rel=self.eps,
                max_iter=self.max_iter,
                polishing=True,
                verbose=False,
            )
            self._pattern = pattern
        else:
            assert self._solver is not None
            self._solver.update(
                Px=problem.hessian[pattern.hessian_rows, pattern.hessian_cols],
                q=problem.gradient,
                Ax=constraints[pattern.constraint_rows, pattern.constraint_cols],
                l=lower,
                u=upper,
            )
        assert self._solver is not None
        result = self._solver.solve(raise_error=False)
        status = str(result.info.status)
        if result.x is None or not status.startswith("solved"):
            self._pattern = None
            raise QpFailedError(f"osqp: {status}")
        return np.asarray(result.x, dtype=float)


SOLVERS = {QuadprogSolver.name: QuadprogSolver, OsqpSolver.name: OsqpSolver}


def make_solver(name: str) -> QpSolver:
    """The solver of a name (``quadprog`` or ``osqp``)."""
    if name not in SOLVERS:
        raise ValueError(f"unknown QP solver {name!r}; known: {', '.join(SOLVERS)}")
    return SOLVERS[name]()
