"""Whole-body controller tick time with quadprog and OSQP, and the full stack's real-time factor.

Each solver drives the in-process sim and estimator through 2 s of standing and four steps;
every tick's time is split into the model update, QP assembly, solve and inverse dynamics. The
baseline, measured in the same run, is the MuJoCo physics step of the same robot. The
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

from lcmtypes import channels
from robot.control.wholebody.controller_session import ControllerSession
from robot.estimation.state_estimator import StateEstimator
from robot.model.robot_description import load_robot_description
from robot.scenario.controller_scenarios import footstep_message, plan_footsteps
from robot.sim.simulation import Simulation

REPO = Path(__file__).resolve().parents[1]
DURATION_S = 6.0
STAGES = ("model_s", "assembly_s", "solve_s", "inverse_dynamics_s", "total_s")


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
        start = time.perf_counter()
        sim.step()
        physics_s.append(time.perf_counter() - start)
    fell = bool(session.mode != 0)
    row = {"fell": float(fell), "physics_step_median_ms": 1e3 * statistics.median(physics_s)}
    for stage, values in stages.items():
        row[f"{stage[:-2]}_median_ms"] = 1e3 * statistics.median(values)
        row[f"{stage[:-2]}_p99_ms"] = 1e3 * _percentile(values, 0.99)
    return row


def real_time_factor() -> float:
    command = [
        sys.executable,
        "-m",
        "robot.scenario.scenario_command",
        "walk",
        "--isolated",
        "--json",
        "--param",
        "steps=4",
        "--param",
        "duration_s=8",
    ]
    completed = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=False)
    lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
    if not lines:
        print(completed.stdout[-2000:], completed.stderr[-2000:], file=sys.stderr)
        return math.nan
    return float(json.loads(lines[-1])["metrics"]["real_time_factor"])


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench controller", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object")
    parser.add_argument("--no-stack", action="store_true", help="skip the full-stack run")
    args = parser.parse_args()
    rows = {solver: measure(solver) for solver in ("quadprog", "osqp")}
    factor = math.nan if args.no_stack else real_time_factor()
    if args.json:
        print(json.dumps({"solvers": rows, "full_stack_real_time_factor": factor}))
        return
    print(f"{'stage':<18} {'quadprog med':>12} {'p99':>7} {'osqp med':>9} {'p99':>7}  [ms]")
    for stage in STAGES:
        key = stage[:-2]
        q, o = rows["quadprog"], rows["osqp"]
        print(
            f"{key:<18} {q[key + '_median_ms']:>12.3f} {q[key + '_p99_ms']:>7.3f} "
            f"{o[key + '_median_ms']:>9.3f} {o[key + '_p99_ms']:>7.3f}"
        )
    for solver, row in rows.items():
        ratio = row["total_median_ms"] / row["physics_step_median_ms"]
        print(
            f"{solver}: tick / MuJoCo step ({row['physics_step_median_ms']:.3f} ms) = "
            f"{ratio:.1f}; fell: {bool(row['fell'])}"
        )
    print(
        f"full stack (sim + estimator + controller processes, lockstep) real-time factor: "
        f"{factor:.2f}"
    )


if __name__ == "__main__":
    main()
