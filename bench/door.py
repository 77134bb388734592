"""Door traversal sweep: N seeds of each door variant through ``bin/scenario door``.

Prints per variant the success rate, median and worst robot time, median wall time, the
failures grouped by leaf, and the median real-time factor against the ``walk`` scenario's
measured in the same run (the door stack adds the behavior process and the door world).
``--detector`` picks where the door objects come from (the scenario's default, or
``ground_truth_scene``, the development aid, which the table names).
Runs are one at a time, each in its own network namespace; a run takes minutes here.
"""

from __future__ import annotations

import argparse
import collections
import json
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
VARIANTS = (("LEFT", "PUSH"), ("LEFT", "PULL"), ("RIGHT", "PUSH"), ("RIGHT", "PULL"))


def run_once(hinge: str, opening: str, seed: int, detector: str | None) -> dict:
    command = [
        sys.executable, "-m", "robot.scenario.scenario_command", "door", "--isolated", "--json",
        "--seed", str(seed), "--param", f"hinge={hinge}", "--param", f"opening={opening}",
    ]
    if detector:
        command += ["--param", f"detector={detector}"]
    completed = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=False)
    lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
    if not lines:
        reason = (completed.stderr.strip().splitlines() or ["no output"])[-1]
        return {
            "success": False,
            "robot_time_s": None,
            "wall_time_s": None,
            "real_time_factor": None,
            "leaf": reason,
        }
    result = json.loads(lines[-1])
    failures = result.get("failures", [])
    # the leaf that stopped the run is the last failure; otherwise the run's own error
    leaf = failures[-1].split(" at ")[0] if failures else result.get("error", "")
    return {
        "success": bool(result["success"]),
        "robot_time_s": result["robot_time_s"],
        "wall_time_s": result["wall_time_s"],
        "real_time_factor": result["metrics"].get("real_time_factor"),
        "leaf": "" if result["success"] else leaf,
    }


def walk_real_time_factor() -> float | None:
    command = [
        sys.executable, "-m", "robot.scenario.scenario_command", "walk", "--isolated", "--json",
        "--param", "steps=4", "--param", "duration_s=8",
    ]
    completed = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=False)
    lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
    return json.loads(lines[-1])["metrics"]["real_time_factor"] if lines else None


def shown(value: float | None, digits: int = 1) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench door", description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3, help="seeds per variant (0 .. N-1)")
    parser.add_argument("--detector", help="the scenario's detector parameter")
    parser.add_argument("--door", help="only this variant, e.g. LEFT,PUSH")
    parser.add_argument("--json", action="store_true", help="one JSON object")
    args = parser.parse_args()
    variants = VARIANTS
    if args.door:
        chosen = tuple(args.door.upper().split(","))
        if chosen not in VARIANTS:
            parser.error(f"--door {args.door!r}: expected one of "
                         + ", ".join(",".join(v) for v in VARIANTS))
        variants = (chosen,)
    baseline = walk_real_time_factor()
    table = {}
    for hinge, opening in variants:
        runs = [run_once(hinge, opening, seed, args.detector) for seed in range(args.seeds)]
        wins = [run for run in runs if run["success"]]
        times = [run["robot_time_s"] for run in wins]
        walls = [run["wall_time_s"] for run in runs if run["wall_time_s"] is not None]
        factors = [run["real_time_factor"] for run in runs if run["real_time_factor"]]
        table[f"{hinge}_{opening}"] = {
            "success_rate": len(wins) / len(runs),
            "robot_time_median_s": statistics.median(times) if times else None,
            "robot_time_worst_s": max(times) if times else None,
            "wall_time_median_s": statistics.median(walls) if walls else None,
            "real_time_factor_median": statistics.median(factors) if factors else None,
            "failures_by_leaf": dict(
                collections.Counter(run["leaf"] for run in runs if not run["success"])
            ),
        }
    if args.json:
        print(json.dumps({"detector": args.detector or "default", "seeds": args.seeds,
                          "walk_real_time_factor": baseline, "variants": table}))
        return
    print(f"detector: {args.detector or 'scenario default'}; seeds 0..{args.seeds - 1}")
    print(f"baseline: the walk scenario's real-time factor in this run: {shown(baseline, 2)}")
    print(f"{'variant':<11} {'success':>8} {'median s':>9} {'worst s':>8} {'wall s':>7} "
          f"{'rtf/walk':>8}  failures")

    for variant, row in table.items():
        failures = "; ".join(f"{count}x {leaf}" for leaf, count in row["failures_by_leaf"].items())
        factor = row["real_time_factor_median"]
        ratio = factor / baseline if factor and baseline else None
        print(f"{variant:<11} {row['success_rate']:>8.0%} {shown(row['robot_time_median_s']):>9} "
              f"{shown(row['robot_time_worst_s']):>8} {shown(row['wall_time_median_s']):>7} "
              f"{shown(ratio, 2):>8}  {failures}")


if __name__ == "__main__":
    main()
