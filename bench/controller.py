"""Whole-body controller tick time with quadprog and OSQP, and the full stack's real-time factor.

Each solver drives the in-process sim and estimator through 2 s of standing and four steps;
every tick's time is split into the model update, QP assembly, solve and inverse dynamics. The
baseline, measured in the same run, is the MuJoCo physics step of the same robot. Each tick and
step is also timed on the thread's CPU-time clock, which leaves out the time spent waiting for a
core: on a shared, loaded machine the wall-clock tail is the scheduler's, the CPU-time one the
controller's. The
real-time factor comes from ``bin/scenario walk`` (sim, estimator and controller as separate
processes in lockstep over loopback UDP multicast, inside a private network namespace).
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import subprocess
import sys
import time
from pathlib import Path

from figures import Figure, print_table

from lcmtypes import channels
from robot.control.wholebody.controller_session import ControllerSession
from robot.estimation.state_estimator import StateEstimator
from robot.model.robot_description import load_robot_description
from robot.scenario.controller_scenarios import footstep_message, plan_footsteps
from robot.sim.simulation import Simulation

REPO = Path(__file__).resolve().parents[1]
DURATION_S = 6.0
STAGES = ("model_s", "assembly_s", "solve_s", "inverse_dynamics_s", "total_s", "cpu_s")


def _percentile(values: list[float], fraction: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def measure(solver: str) -> dict[str, float]:
    description = load_robot_description()
    sim = Simulation("flat", description=description)
    estimator = StateEstimator(description)
    session = ControllerSession(description, solver=solver)
    stages: dict[str, list[float]] = {stage: [] for stage in STAGES}
    physics_s: list[float] = []
    physics_cpu_s: list[float] = []
    for tick in range(int(DURATION_S / sim.timestep_s)):
        sensors = sim.sensors_message()
        state = estimator.update(sensors)
        if tick == 1000:
            planned = plan_footsteps(state, 4, 0.25, 0.0, 0.0, "LEFT")
            session.command(channels.CONTROLLER_FOOTSTEPS, footstep_message(planned, 0.7, 0.25))
        output = session.tick(state)
        result = session.controller_result
        if result is not None:
            for stage in STAGES:
                stages[stage].append(getattr(result.timing, stage))
        sim.apply(output.joint_command)
        start, start_cpu = time.perf_counter(), time.thread_time()
        sim.step()
        physics_s.append(time.perf_counter() - start)
        physics_cpu_s.append(time.thread_time() - start_cpu)
    fell = bool(session.mode != 0)
    solver_counts = {
        f"{kind}_solves": float(getattr(session.controller.solver, f"{kind}_solves", 0))
        for kind in ("direct", "quadprog")
    }
    row = {
        "fell": float(fell),
        "physics_step_median_ms": 1e3 * statistics.median(physics_s),
        "physics_step_cpu_median_ms": 1e3 * statistics.median(physics_cpu_s),
        **solver_counts,
    }
    for stage, values in stages.items():
        row[f"{stage[:-2]}_median_ms"] = 1e3 * statistics.median(values)
        row[f"{stage[:-2]}_p99_ms"] = 1e3 * _percentile(values, 0.99)
    return row


def real_time_factor() -> float:
    command = [
        sys.executable, "-m", "robot.scenario.scenario_command", "walk", "--isolated", "--json",
        "--param", "steps=4", "--param", "duration_s=8",
    ]
    completed = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=False)
    lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
    if not lines:
        print(completed.stdout[-2000:], completed.stderr[-2000:], file=sys.stderr)
        return math.nan
    return float(json.loads(lines[-1])["metrics"]["real_time_factor"])


def figures(rows: dict[str, dict[str, float]], factor: float) -> list[Figure]:
    """The issue's targets: the quadprog tick against the MuJoCo step, the stack's speed."""
    row = rows["quadprog"]
    step_ms = row["physics_step_median_ms"]
    baseline = f"MuJoCo step median {step_ms:.3f} ms"
    cpu_step_ms = row["physics_step_cpu_median_ms"]
    cpu_baseline = f"MuJoCo step CPU median {cpu_step_ms:.3f} ms"
    stack = [] if math.isnan(factor) else [
        Figure("lockstep 3-process real-time factor", factor, "x", 1.0, higher_is_better=True)
    ]
    return [
        Figure("controller tick median (quadprog)", row["total_median_ms"], "ms", 0.5,
               row["total_median_ms"] / step_ms, 3.5, baseline),
        Figure("controller tick p99 (quadprog)", row["total_p99_ms"], "ms", 1.0,
               row["total_p99_ms"] / step_ms, 7.0, baseline),
        Figure("controller tick CPU median (quadprog)", row["cpu_median_ms"], "ms", 0.5,
               row["cpu_median_ms"] / cpu_step_ms, 3.5, cpu_baseline),
        Figure("controller tick CPU p99 (quadprog)", row["cpu_p99_ms"], "ms", 1.0,
               row["cpu_p99_ms"] / cpu_step_ms, 7.0, cpu_baseline),
        Figure("controller tick median (osqp)", rows["osqp"]["total_median_ms"], "ms", None,
               rows["osqp"]["total_median_ms"] / rows["osqp"]["physics_step_median_ms"], None,
               f"MuJoCo step median {rows['osqp']['physics_step_median_ms']:.3f} ms"),
        *stack,
    ]


def run(no_stack: bool = False) -> tuple[dict[str, dict[str, float]], float]:
    """Both solvers' rows and the full stack's real-time factor (NaN when skipped)."""
    rows = {solver: measure(solver) for solver in ("quadprog", "osqp")}
    return rows, math.nan if no_stack else real_time_factor()


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench controller", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object")
    parser.add_argument("--no-stack", action="store_true", help="skip the full-stack run")
    args = parser.parse_args()
    rows, factor = run(args.no_stack)
    if args.json:
        print(json.dumps({"solvers": rows, "full_stack_real_time_factor": factor,
                          "figures": [f.as_json() for f in figures(rows, factor)]}))
        return
    print(f"{'stage':<18} {'quadprog med':>12} {'p99':>7} {'osqp med':>9} {'p99':>7}  [ms]")
    for stage in STAGES:
        key = stage[:-2]
        q, o = rows["quadprog"], rows["osqp"]
        print(f"{key:<18} {q[key + '_median_ms']:>12.3f} {q[key + '_p99_ms']:>7.3f} "
              f"{o[key + '_median_ms']:>9.3f} {o[key + '_p99_ms']:>7.3f}")
    for solver, row in rows.items():
        ratio = row["total_median_ms"] / row["physics_step_median_ms"]
        print(f"{solver}: tick / MuJoCo step ({row['physics_step_median_ms']:.3f} ms) = "
              f"{ratio:.1f}; fell: {bool(row['fell'])}")
    q = rows["quadprog"]
    print(f"quadprog: {q['direct_solves']:.0f} ticks answered by a verified working set, "
          f"{q['quadprog_solves']:.0f} by quadprog itself")
    print(f"load average: {' '.join(Path('/proc/loadavg').read_text().split()[:3])}")
    print(f"full stack (sim + estimator + controller processes, lockstep) real-time factor: "
          f"{factor:.2f}")
    print()
    print_table(figures(rows, factor))


if __name__ == "__main__":
    main()
