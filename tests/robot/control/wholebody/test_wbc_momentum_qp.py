"""The momentum QP of the standing robot: built from the real model, solved by both solvers."""

from __future__ import annotations

import numpy as np
import pytest
import quadprog

from robot.control.wholebody.contact_basis import contact_force_map, friction_basis
from robot.control.wholebody.controller_errors import QpFailedError
from robot.control.wholebody.momentum_qp import (
    MomentumObjective,
    QpProblem,
    Regularization,
    build_qp,
    joint_torques,
)
from robot.control.wholebody.motion_task import JointTask, MotionTask
from robot.control.wholebody.qp_solvers import (
    SOLVERS,
    OsqpSolver,
    QpSolver,
    QuadprogSolver,
    make_solver,
)
from robot.control.wholebody.whole_body_model import GRAVITY_M_PER_S2, WholeBodyModel

RHO_MIN_N = 2.0
# OSQP stops at eps = 1e-6 (absolute and relative) and then polishes: it re-solves the KKT system
# of the active set it found, which gives the exact minimizer up to the factorization's rounding
# (measured: 4e-13 in qdd, 3e-9 N in rho of about 30 N). 1e-6 is OSQP's own eps, far above that
# rounding and far below any difference a wrong active set or a stale warm start would make
# (the second problem below moves the solution by about 0.6).
AGREEMENT_TOL = 1e-6


def _force_map(model: WholeBodyModel) -> np.ndarray:
    maps = []
    for side, frame in (("LEFT", "left_sole"), ("RIGHT", "right_sole")):
        _, jacobian = model.contact_points(side)
        maps.append(contact_force_map(jacobian, friction_basis(model.pose(frame).rotation, 0.6)))
    return np.hstack(maps)


def _problem(
    model: WholeBodyModel,
    *,
    momentum_rate: np.ndarray | None = None,
    rho_min: float = RHO_MIN_N,
    joint_acceleration_limit: float = 300.0,
) -> QpProblem:
    """Both feet held still, the pelvis upright, the joints near rest, the momentum steady."""
    tasks = [
        MotionTask(frame, model.jacobian(frame), np.zeros(6), model.drift(frame), np.full(6, 50.0))
        for frame in ("left_sole", "right_sole")
    ]
    tasks.append(
        MotionTask(
            "pelvis",
            model.jacobian("pelvis")[3:],
            np.zeros(3),
            model.drift("pelvis")[3:],
            np.full(3, 5.0),
        )
    )
    joints = model.nv - 6
    posture = JointTask("posture", np.arange(6, model.nv), np.zeros(joints), np.full(joints, 0.01))
    return build_qp(
        mass_matrix=model.mass_matrix,
        nonlinear_effects=model.nonlinear_effects,
        centroidal_matrix=model.centroidal_matrix,
        centroidal_drift=model.centroidal_drift,
        contact_force_map=_force_map(model),
        momentum=MomentumObjective(
            np.zeros(6) if momentum_rate is None else momentum_rate,
            np.array([0.05, 0.05, 0.05, 0.005, 0.005, 0.005]),
        ),
        motion_tasks=tasks,
        joint_tasks=[posture],
        regularization=Regularization(),
        rho_min=rho_min,
        joint_acceleration_lower=np.full(joints, -joint_acceleration_limit),
        joint_acceleration_upper=np.full(joints, joint_acceleration_limit),
    )


def test_the_problem_has_the_documented_layout(standing_model: WholeBodyModel) -> None:
    problem = _problem(standing_model)
    nv, n = standing_model.nv, standing_model.nv + 32  # two feet, four corners, four vectors
    assert problem.hessian.shape == (n, n)
    assert problem.equality_matrix.shape == (6, n)
    np.testing.assert_allclose(problem.hessian, problem.hessian.T, atol=1e-9)
    assert np.linalg.eigvalsh(problem.hessian).min() > 0.0
    np.testing.assert_array_equal(problem.lower[:6], -np.inf)
    np.testing.assert_array_equal(problem.upper[:6], np.inf)
    np.testing.assert_array_equal(problem.lower[6:nv], -300.0)
    np.testing.assert_array_equal(problem.lower[nv:], RHO_MIN_N)
    np.testing.assert_array_equal(problem.upper[nv:], np.inf)


def test_the_quadprog_solution_keeps_the_floating_base_equation(
    standing_model: WholeBodyModel,
) -> None:
    problem = _problem(standing_model)
    solution = QuadprogSolver().solve(problem)
    residual = problem.equality_matrix @ solution - problem.equality_vector
    np.testing.assert_allclose(residual, 0.0, atol=1e-8)
    assert np.all(solution[standing_model.nv :] >= RHO_MIN_N - 1e-9)


def test_standing_still_the_feet_carry_the_weight_and_nothing_accelerates(
    standing_model: WholeBodyModel,
) -> None:
    model = standing_model
    solution = QuadprogSolver().solve(_problem(model))
    qdd, rho = solution[: model.nv], solution[model.nv :]
    force_in_world = (_force_map(model) @ rho)[:3]  # the free flyer's linear rows, pelvis upright
    weight_n = model.total_mass_kg * GRAVITY_M_PER_S2
    assert force_in_world[2] == pytest.approx(weight_n, rel=1e-3)
    np.testing.assert_allclose(force_in_world[:2], 0.0, atol=1.0)
    assert np.abs(qdd).max() < 0.1


def test_joint_torques_leave_the_floating_base_unactuated(standing_model: WholeBodyModel) -> None:
    model = standing_model
    solution = QuadprogSolver().solve(_problem(model))
    torques = joint_torques(solution, model.mass_matrix, model.nonlinear_effects, _force_map(model))
    assert torques.shape == (model.nv,)
    np.testing.assert_allclose(torques[:6], 0.0, atol=1e-8)
    # the knees hold the robot up: not a vector of zeros
    assert np.abs(torques[6:]).max() > 1.0


def test_a_binding_rho_minimum_is_kept(standing_model: WholeBodyModel) -> None:
    # unbounded, every multiplier is 25..30 N here; 27 N must bind some of them
    model = standing_model
    free = QuadprogSolver().solve(_problem(model))[model.nv :]
    assert free.min() < 27.0
    bound = QuadprogSolver().solve(_problem(model, rho_min=27.0))[model.nv :]
    assert bound.min() >= 27.0 - 1e-9
    assert bound.min() == pytest.approx(27.0, abs=1e-6)


def test_quadprog_and_osqp_find_the_same_minimizer(standing_model: WholeBodyModel) -> None:
    problem = _problem(standing_model)
    exact = QuadprogSolver().solve(problem)
    approximate = OsqpSolver().solve(problem)
    np.testing.assert_allclose(approximate, exact, rtol=0.0, atol=AGREEMENT_TOL)


def test_a_warm_started_osqp_agrees_with_quadprog_on_the_next_tick(
    description, standing_q: np.ndarray
) -> None:
    model = WholeBodyModel(description)
    model.update(standing_q, np.zeros(model.nv))
    osqp_solver = OsqpSolver()
    first = _problem(model)
    osqp_solver.solve(first)
    pattern = osqp_solver._pattern  # noqa: SLF001 - the warm path is what is under test
    # the next tick: a little motion and a momentum rate asked for, same size
    rng = np.random.default_rng(3)
    model.update(standing_q, 0.02 * rng.standard_normal(model.nv))
    second = _problem(model, momentum_rate=np.array([5.0, -3.0, 10.0, 0.5, 0.0, -0.2]))
    warm = osqp_solver.solve(second)
    assert osqp_solver._pattern is pattern  # noqa: SLF001 - updated, not set up again
    exact = QuadprogSolver().solve(second)
    assert np.abs(exact - QuadprogSolver().solve(first)).max() > 100 * AGREEMENT_TOL
    np.testing.assert_allclose(warm, exact, rtol=0.0, atol=AGREEMENT_TOL)


def _unbalanced(problem: QpProblem, nv: int) -> QpProblem:
    # every acceleration pinned at zero and every multiplier at rho_min: 32 x 2 N cannot hold up
    # 750 N, so the floating-base rows have no solution
    n = problem.hessian.shape[0]
    pinned = np.concatenate([np.zeros(nv), np.full(n - nv, RHO_MIN_N)])
    return problem._replace(lower=pinned, upper=pinned.copy())


@pytest.mark.parametrize("solver", [QuadprogSolver(), OsqpSolver()], ids=lambda s: s.name)
def test_an_infeasible_problem_raises_qp_failed(
    standing_model: WholeBodyModel, solver: QpSolver
) -> None:
    problem = _unbalanced(_problem(standing_model), standing_model.nv)
    with pytest.raises(QpFailedError, match=solver.name):
        solver.solve(problem)


def test_osqp_solves_again_after_a_failure(standing_model: WholeBodyModel) -> None:
    solver = OsqpSolver()
    good = _problem(standing_model)
    with pytest.raises(QpFailedError):
        solver.solve(_unbalanced(good, standing_model.nv))
    np.testing.assert_allclose(
        solver.solve(good), QuadprogSolver().solve(good), rtol=0.0, atol=AGREEMENT_TOL
    )


def test_quadprog_reports_crossed_bounds_as_a_failed_qp(standing_model: WholeBodyModel) -> None:
    problem = _problem(standing_model, joint_acceleration_limit=-1.0)
    with pytest.raises(QpFailedError, match="quadprog"):
        QuadprogSolver().solve(problem)


def test_osqp_reports_crossed_bounds_as_a_failed_qp(standing_model: WholeBodyModel) -> None:
    with pytest.raises(QpFailedError, match="osqp"):
        OsqpSolver().solve(_problem(standing_model, joint_acceleration_limit=-1.0))


def test_a_warm_osqp_does_not_return_a_stale_solution_for_crossed_bounds(
    standing_model: WholeBodyModel,
) -> None:
    solver = OsqpSolver()
    solver.solve(_problem(standing_model))
    crossed = _problem(standing_model, joint_acceleration_limit=-1.0)
    with pytest.raises(QpFailedError, match="osqp"):
        solution = solver.solve(crossed)
        # what the caller got: accelerations outside the bounds it asked for
        assert np.all(solution >= crossed.lower - 1e-6)


def test_make_solver_builds_each_known_solver() -> None:
    assert isinstance(make_solver("quadprog"), QuadprogSolver)
    assert isinstance(make_solver("osqp"), OsqpSolver)
    assert set(SOLVERS) == {"quadprog", "osqp"}


def test_an_unknown_solver_name_lists_the_known_ones() -> None:
    with pytest.raises(ValueError, match=r"unknown QP solver 'nope'; known: quadprog, osqp"):
        make_solver("nope")


def _moving_with_binding_bounds(
    description, standing_q: np.ndarray
) -> tuple[WholeBodyModel, QpProblem]:
    # a moving robot asked for a large momentum rate, with multipliers held at 20 N or more
    model = WholeBodyModel(description)
    rng = np.random.default_rng(5)
    model.update(standing_q, 0.05 * rng.standard_normal(model.nv))
    problem = _problem(
        model, momentum_rate=np.array([40.0, -30.0, 60.0, 2.0, -1.0, 0.5]), rho_min=20.0
    )
    return model, problem


def test_the_reduced_quadprog_solve_is_the_minimizer_of_the_full_problem(
    description, standing_q: np.ndarray
) -> None:
    # quadprog straight on the whole problem: every equality row and every finite bound
    model, problem = _moving_with_binding_bounds(description, standing_q)
    n = problem.hessian.shape[0]
    finite_lower, finite_upper = np.isfinite(problem.lower), np.isfinite(problem.upper)
    rows = np.vstack(
        [problem.equality_matrix, np.eye(n)[finite_lower], -np.eye(n)[finite_upper]]
    )
    bounds = np.concatenate(
        [problem.equality_vector, problem.lower[finite_lower], -problem.upper[finite_upper]]
    )
    full = quadprog.solve_qp(problem.hessian, -problem.gradient, rows.T, bounds, 6)[0]
    solver = QuadprogSolver()
    reduced = solver.solve(problem)
    assert np.sum(reduced[model.nv :] < 20.0 + 1e-9) > 0  # some bounds bind
    np.testing.assert_allclose(reduced, full, rtol=0.0, atol=1e-8)
    # and again from the working set the first solve left
    np.testing.assert_allclose(solver.solve(problem), full, rtol=0.0, atol=1e-8)


def test_quadprog_itself_answers_when_no_working_set_is_verified(
    description, standing_q: np.ndarray
) -> None:
    _, problem = _moving_with_binding_bounds(description, standing_q)
    direct = QuadprogSolver()
    verified = direct.solve(problem)
    assert (direct.direct_solves, direct.quadprog_solves) == (1, 0)
    # without the size of its dense block the working-set solve declines: quadprog answers
    general = QuadprogSolver()
    answer = general.solve(problem._replace(dense_size=None))
    assert (general.direct_solves, general.quadprog_solves) == (0, 1)
    np.testing.assert_allclose(answer, verified, rtol=0.0, atol=1e-8)
    np.testing.assert_allclose(general.solve(problem), verified, rtol=0.0, atol=1e-8)
    assert general.direct_solves == 1
