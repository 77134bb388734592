"""The QP solvers the controller can use: quadprog (default, exact) and OSQP (warm-started)."""

from __future__ import annotations

import abc
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import osqp
import quadprog
import scipy.sparse as sparse

from robot.control.wholebody.controller_errors import QpFailedError
from robot.control.wholebody.momentum_qp import QpProblem

FloatArray = npt.NDArray[np.float64]


class QpSolver(abc.ABC):
    """Solves ``QpProblem``s; raises ``QpFailedError`` when there is no solution."""

    name: str = ""

    @abc.abstractmethod
    def solve(self, problem: QpProblem) -> FloatArray:
        """The minimizer of the problem."""


class QuadprogSolver(QpSolver):
    """Goldfarb-Idnani dual active set (quadprog): exact, needs a positive definite Hessian.

    Finite bounds become one-sided inequality rows. Most bounds are far from active, so a
    solve first keeps only the bounds that were active or violated before; if the answer
    breaks any other bound, those join and it solves again. The problem is strictly convex, so
    an answer that meets every bound is the minimizer of the full problem.

    Args:
        tolerance: how far past a bound a kept-out bound may be before it joins [-].
    """

    name = "quadprog"

    def __init__(self, tolerance: float = 1e-9) -> None:
        self.tolerance = tolerance
        self._working: npt.NDArray[np.bool_] | None = None

    def solve(self, problem: QpProblem) -> FloatArray:
        """The exact minimizer."""
        n = problem.hessian.shape[0]
        # rows of the bounds: +x >= lower, -x >= -upper, for every finite one
        sign = np.concatenate([np.ones(n), -np.ones(n)])
        variable = np.concatenate([np.arange(n), np.arange(n)])
        value = np.concatenate([problem.lower, -problem.upper])
        finite = np.isfinite(value)
        sign, variable, value = sign[finite], variable[finite], value[finite]
        working = self._working
        if working is None or len(working) != len(value):
            working = np.ones(len(value), dtype=bool)
        for _ in range(4):
            solution = self._solve(problem, sign[working], variable[working], value[working])
            slack = sign * solution[variable] - value
            violated = slack < -self.tolerance
            if not np.any(violated & ~working):
                break
            working = working | violated
        else:
            working = np.ones(len(value), dtype=bool)
            solution = self._solve(problem, sign, variable, value)
            slack = sign * solution[variable] - value
        # next tick starts from the bounds that are active now
        self._working = slack < 1e-6 * np.maximum(1.0, np.abs(value))
        return solution

    def _solve(
        self,
        problem: QpProblem,
        sign: FloatArray,
        variable: npt.NDArray[np.int64],
        value: FloatArray,
    ) -> FloatArray:
        n = problem.hessian.shape[0]
        rows = np.zeros((len(value), n))
        rows[np.arange(len(value)), variable] = sign
        constraints = np.vstack([problem.equality_matrix, rows])
        bounds = np.concatenate([problem.equality_vector, value])
        try:
            solution = quadprog.solve_qp(
                problem.hessian,
                -problem.gradient,
                constraints.T,
                bounds,
                problem.equality_matrix.shape[0],
            )[0]
        except ValueError as error:
            self._working = None
            raise QpFailedError(f"quadprog: {error}") from error
        return np.asarray(solution, dtype=float)


class _OsqpPattern(NamedTuple):
    # coordinates of the stored entries, in CSC order (by column, then row)
    size: int
    hessian_rows: npt.NDArray[np.int64]
    hessian_cols: npt.NDArray[np.int64]
    constraint_rows: npt.NDArray[np.int64]
    constraint_cols: npt.NDArray[np.int64]


def _pattern(n: int, m_eq: int) -> _OsqpPattern:
    hessian_rows, hessian_cols = np.triu_indices(n)
    # the equality rows are dense; the bounds are the identity below them
    eq_rows, eq_cols = np.indices((m_eq, n)).reshape(2, -1)
    constraint_rows = np.concatenate([eq_rows, m_eq + np.arange(n)])
    constraint_cols = np.concatenate([eq_cols, np.arange(n)])
    h_order = np.lexsort((hessian_rows, hessian_cols))
    c_order = np.lexsort((constraint_rows, constraint_cols))
    return _OsqpPattern(
        n,
        hessian_rows[h_order],
        hessian_cols[h_order],
        constraint_rows[c_order],
        constraint_cols[c_order],
    )


class OsqpSolver(QpSolver):
    """ADMM (OSQP), warm-started from the previous tick while the problem keeps its size.

    The sparsity pattern is fixed per problem size (dense Hessian triangle, dense equality rows,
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
        pattern = self._pattern
        if pattern is None or pattern.size != n:
            pattern = _pattern(n, m_eq)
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
