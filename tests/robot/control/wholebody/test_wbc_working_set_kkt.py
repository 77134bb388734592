"""The verified working-set solve: the exact minimizer or nothing, never a wrong answer."""

from __future__ import annotations

import numpy as np
import pytest
import quadprog

from robot.control.wholebody.momentum_qp import QpProblem
from robot.control.wholebody.working_set_kkt import bound_rows, solve_with_working_set

DENSE, DIAGONAL, EQUALITIES = 12, 8, 3
# a few bounds bind, as on most controller ticks
GRADIENT_SCALE = 1.5


def _problem(seed: int, *, rho_min: float = 0.5) -> QpProblem:
    # the momentum QP's shape: a dense block, a diagonal block with no coupling, equality rows
    # over both, box bounds on the dense block's tail and lower bounds on the diagonal block
    rng = np.random.default_rng(seed)
    n = DENSE + DIAGONAL
    rows = rng.standard_normal((DENSE + 4, DENSE))
    hessian = np.zeros((n, n))
    hessian[:DENSE, :DENSE] = rows.T @ rows + 1e-3 * np.eye(DENSE)
    hessian[DENSE:, DENSE:] = np.diag(rng.uniform(1e-3, 1e-1, DIAGONAL))
    lower = np.full(n, -np.inf)
    upper = np.full(n, np.inf)
    lower[EQUALITIES:DENSE] = -1.0
    upper[EQUALITIES:DENSE] = 1.0
    lower[DENSE:] = rho_min
    return QpProblem(
        hessian,
        GRADIENT_SCALE * rng.standard_normal(n),
        rng.standard_normal((EQUALITIES, n)),
        rng.standard_normal(EQUALITIES),
        lower,
        upper,
        DENSE,
    )


def _quadprog(problem: QpProblem) -> np.ndarray:
    n = len(problem.gradient)
    finite_lower, finite_upper = np.isfinite(problem.lower), np.isfinite(problem.upper)
    rows = np.vstack([problem.equality_matrix, np.eye(n)[finite_lower], -np.eye(n)[finite_upper]])
    bounds = np.concatenate(
        [problem.equality_vector, problem.lower[finite_lower], -problem.upper[finite_upper]]
    )
    return quadprog.solve_qp(problem.hessian, -problem.gradient, rows.T, bounds, EQUALITIES)[0]


@pytest.mark.parametrize("seed", range(20))
def test_an_answer_is_quadprogs_minimizer_and_its_bounds_verify_again_at_once(seed: int) -> None:
    problem = _problem(seed)
    rows = bound_rows(problem.lower, problem.upper)
    exact = _quadprog(problem)
    for guess in (np.zeros(len(rows.value), bool), rows.sign > 0):
        result = solve_with_working_set(problem, rows, guess, 1e-9)
        if result is None:
            continue  # not verified within the guesses: the caller's solver decides
        np.testing.assert_allclose(result.solution, exact, rtol=0.0, atol=1e-8)
        again = solve_with_working_set(problem, rows, result.active, 1e-9)
        assert again is not None and again.guesses == 1
        np.testing.assert_allclose(again.solution, exact, rtol=0.0, atol=1e-8)


def test_the_bounds_active_at_the_minimizer_verify_in_one_guess() -> None:
    verified = 0
    for seed in range(20):
        problem = _problem(seed)
        rows = bound_rows(problem.lower, problem.upper)
        exact = _quadprog(problem)
        active = rows.sign * exact[rows.variable] - rows.value < 1e-9
        assert active.any()
        result = solve_with_working_set(problem, rows, active, 1e-9)
        assert result is not None and result.guesses == 1
        np.testing.assert_allclose(result.solution, exact, rtol=0.0, atol=1e-8)
        from_nothing = solve_with_working_set(problem, rows, np.zeros_like(active), 1e-9)
        verified += from_nothing is not None
    # from no guess at all, most are found within the guesses allowed
    assert verified >= 12


def test_a_contradictory_guess_gives_no_answer() -> None:
    # every bound at once: the lower and the upper bound of one variable
    problem = _problem(3)
    rows = bound_rows(problem.lower, problem.upper)
    assert solve_with_working_set(problem, rows, np.ones(len(rows.value), bool), 1e-9) is None


def test_an_infeasible_problem_is_never_verified() -> None:
    problem = _problem(4)
    # every multiplier at its minimum and the dense block pinned: the equality rows cannot hold
    pinned = problem.lower.copy()
    pinned[:DENSE] = 0.0
    infeasible = problem._replace(lower=pinned, upper=np.where(np.isfinite(pinned), pinned, 0.0))
    rows = bound_rows(infeasible.lower, infeasible.upper)
    for guess in (np.zeros(len(rows.value), bool), np.ones(len(rows.value), bool)):
        assert solve_with_working_set(infeasible, rows, guess, 1e-9) is None


def test_a_problem_without_its_diagonal_block_size_is_left_to_the_caller() -> None:
    problem = _problem(5)._replace(dense_size=None)
    rows = bound_rows(problem.lower, problem.upper)
    assert solve_with_working_set(problem, rows, np.zeros(len(rows.value), bool), 1e-9) is None


def test_bound_rows_list_the_finite_lower_then_upper_bounds() -> None:
    rows = bound_rows(np.array([-np.inf, 0.0, 1.0]), np.array([2.0, np.inf, 3.0]))
    np.testing.assert_array_equal(rows.sign, [1.0, 1.0, -1.0, -1.0])
    np.testing.assert_array_equal(rows.variable, [1, 2, 0, 2])
    np.testing.assert_array_equal(rows.value, [0.0, 1.0, -2.0, -3.0])
