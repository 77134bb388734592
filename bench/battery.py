"""The randomized replication battery at scale: schedules run, converged, edits lost, and ticks
to converge, against the same schedules on a reliable network measured in the same run.

Each schedule (``behaviors.sync.battery.ReplicationSchedule``) is one robot and three operators
editing one tree while the network loses up to 30 % of deliveries, duplicates up to 20 %, delays
each by 0..4 ticks and reorders them; every process's clock is hours off and runs at 0.5..1.5
times the rate; operators restart and the last one joins late. Then edits stop, the network turns
reliable, and every replica must agree with the robot, with every write a surviving replica held.
The baseline runs schedules with the same seeds on a reliable network without restarts. Schedules
run in worker processes, one per core. Exit status 1 when any schedule fails; each failure prints
the command that replays it.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import statistics
import sys
import time
from collections.abc import Iterator, Sequence
from dataclasses import replace

from figures import Figure, print_table

from behaviors.io import BehaviorFileLoader
from behaviors.sync.battery import BatterySettings, ReplicationSchedule, ScheduleResult

EDITING_TICKS = 45
PROGRESS_EVERY = 500
CHUNK = 25
_loader: BehaviorFileLoader | None = None


def run_one(job: tuple[int, BatterySettings]) -> tuple[ScheduleResult, float]:
    """One schedule in a worker: its verdict (recent actions kept only for failures) and CPU [s]."""
    global _loader
    if _loader is None:
        _loader = BehaviorFileLoader()
    seed, settings = job
    start = time.process_time()
    result = ReplicationSchedule(seed, settings, _loader).run()
    cpu_s = time.process_time() - start
    if result.ok:
        result = result._replace(recent_actions=())
    return result, cpu_s


def run_all(
    seeds: Sequence[int], settings: BatterySettings, workers: int, progress: bool = False
) -> list[tuple[ScheduleResult, float]]:
    """Every seed's schedule, in worker processes when ``workers`` > 1; with ``progress``, a
    line on stderr every ``PROGRESS_EVERY`` schedules (a long run shows how far it is)."""
    jobs = [(seed, settings) for seed in seeds]
    results: list[tuple[ScheduleResult, float]] = []
    if workers <= 1 or len(jobs) < 2 * CHUNK:
        outcomes = map(run_one, jobs)
        return _collect(outcomes, results, progress)
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        return _collect(pool.imap(run_one, jobs, chunksize=CHUNK), results, progress)


def _collect(
    outcomes: Iterator[tuple[ScheduleResult, float]],
    results: list[tuple[ScheduleResult, float]],
    progress: bool,
) -> list[tuple[ScheduleResult, float]]:
    start_s = time.perf_counter()
    for outcome in outcomes:
        results.append(outcome)
        if progress and not outcome[0].ok:
            print(f"  FAILED seed {outcome[0].seed}: {outcome[0].problems[0]}", file=sys.stderr,
                  flush=True)
        if progress and len(results) % PROGRESS_EVERY == 0:
            verdicts = [result for result, _ in results]
            print(
                f"  ... {len(results)} schedules, {sum(r.converged for r in verdicts)} converged, "
                f"{sum(r.lost_edits for r in verdicts)} edits lost, worst ticks to converge "
                f"{max(r.ticks_to_converge or 0 for r in verdicts)}, "
                f"{time.perf_counter() - start_s:.0f} s",
                file=sys.stderr,
                flush=True,
            )
    return results


def summary(results: list[tuple[ScheduleResult, float]]) -> dict[str, float | int | None]:
    """Counts and convergence ticks of a set of schedules."""
    verdicts = [result for result, _ in results]
    ticks = [r.ticks_to_converge for r in verdicts if r.ticks_to_converge is not None]
    worst = max(verdicts, key=lambda r: r.ticks_to_converge or 0)
    return {
        "schedules": len(verdicts),
        "converged": sum(r.converged for r in verdicts),
        "edits_lost": sum(r.lost_edits for r in verdicts),
        "writes_checked": sum(r.writes_checked for r in verdicts),
        "worst_ticks_to_converge": max(ticks) if ticks else None,
        "worst_seed": worst.seed,
        "mean_ticks_to_converge": statistics.fmean(ticks) if ticks else None,
        "cpu_ms_per_schedule": 1000 * statistics.fmean(cpu for _, cpu in results),
        "messages_sent": sum(r.sent for r in verdicts),
        "restarts": sum(r.actions.get("restart", 0) for r in verdicts),
        "late_joins": sum(r.actions.get("late-join", 0) for r in verdicts),
        "edits": sum(
            count
            for r in verdicts
            for kind, count in r.actions.items()
            if kind not in ("restart", "join", "late-join", "started", "refused-move")
        ),
    }


def figures(battery: dict, baseline: dict) -> list[Figure]:
    """Converged fraction and lost edits (absolute), ticks to converge and CPU (ratios)."""
    reliable = f"reliable network, {baseline['schedules']} schedules"

    def ratio(key: str) -> float | None:
        if battery[key] is None or not baseline[key]:
            return None
        return battery[key] / baseline[key]

    return [
        Figure(
            "battery schedules converged",
            battery["converged"] / battery["schedules"],
            "",
            1.0,
            higher_is_better=True,
        ),
        Figure("battery edits lost", battery["edits_lost"], "", 0),
        Figure(
            "battery worst ticks to converge",
            battery["worst_ticks_to_converge"] or 0,
            "tk",
            None,
            ratio("worst_ticks_to_converge"),
            None,
            f"{reliable}: {baseline['worst_ticks_to_converge']} ticks",
        ),
        Figure(
            "battery mean ticks to converge",
            battery["mean_ticks_to_converge"] or 0,
            "tk",
            None,
            ratio("mean_ticks_to_converge"),
            None,
            f"{reliable}: {baseline['mean_ticks_to_converge']:.1f} ticks",
        ),
        Figure(
            "battery CPU per schedule",
            battery["cpu_ms_per_schedule"],
            "ms",
            None,
            ratio("cpu_ms_per_schedule"),
            None,
            f"{reliable}: {baseline['cpu_ms_per_schedule']:.0f} ms",
        ),
    ]


def replay_command(seed: int, ticks: int) -> str:
    return f"bin/bench battery --schedules 1 --first-seed {seed} --ticks {ticks} --trace"


def main() -> int:
    parser = argparse.ArgumentParser(prog="bench battery", description=__doc__.splitlines()[0])
    parser.add_argument("--schedules", type=int, default=1000, help="schedules to run")
    parser.add_argument("--first-seed", type=int, default=0, help="seed of the first schedule")
    parser.add_argument(
        "--ticks",
        type=int,
        default=EDITING_TICKS,
        help="editing ticks per schedule (30 Hz), before the quiet phase",
    )
    parser.add_argument(
        "--workers",
        type=int,
        default=os.cpu_count() or 1,
        help="worker processes (default: one per core)",
    )
    parser.add_argument(
        "--trace", action="store_true", help="print every action (for replaying one schedule)"
    )
    parser.add_argument("--json", action="store_true", help="one JSON object of the summary")
    args = parser.parse_args()
    if args.schedules < 1 or args.workers < 1:
        parser.error("--schedules and --workers must be at least 1")
    try:
        settings = BatterySettings(ticks=args.ticks)
    except ValueError as error:
        parser.error(str(error))
    seeds = range(args.first_seed, args.first_seed + args.schedules)
    if args.trace:
        for seed in seeds:
            result = ReplicationSchedule(seed, settings, trace=print).run()
            print(
                f"seed {seed}: {'ok' if result.ok else 'FAILED'}; ticks to converge "
                f"{result.ticks_to_converge}; edits lost {result.lost_edits}"
            )
            for problem in result.problems:
                print("  " + problem)
        return 0
    reliable = replace(settings, max_loss=0.0, max_duplication=0.0, restart_probability=0.0)
    baseline_seeds = seeds[: max(10, min(500, args.schedules // 10))]
    wall_start = time.perf_counter()
    battery_results = run_all(seeds, settings, args.workers, progress=True)
    battery_wall_s = time.perf_counter() - wall_start
    baseline_results = run_all(baseline_seeds, reliable, args.workers)
    battery, baseline = summary(battery_results), summary(baseline_results)
    failures = [result for result, _ in battery_results + baseline_results if not result.ok]
    if args.json:
        print(
            json.dumps(
                {
                    "battery": battery,
                    "baseline": baseline,
                    "wall_s": battery_wall_s,
                    "failed_seeds": [result.seed for result in failures],
                }
            )
        )
        return 1 if failures else 0
    print(
        f"replication battery: 1 robot, {settings.operators} operators, {settings.ticks} "
        f"editing ticks, loss 0..{settings.max_loss:.0%}, duplication "
        f"0..{settings.max_duplication:.0%}, delay 0..{settings.max_delay} ticks with "
        f"reordering, clocks +-{settings.max_skew_s / 3600:g} h at rate 0.5..1.5, operator "
        f"restarts {settings.restart_probability:.1%}/tick, one late join; seeds "
        f"{seeds.start}..{seeds.stop - 1}; {args.workers} workers, {battery_wall_s:.0f} s wall"
    )
    print(f"  schedules run            {battery['schedules']}")
    print(f"  converged                {battery['converged']}")
    print(
        f"  edits lost               {battery['edits_lost']} "
        f"(of {battery['writes_checked']} writes checked)"
    )
    print(
        f"  worst ticks to converge  {battery['worst_ticks_to_converge']} "
        f"(seed {battery['worst_seed']})"
    )
    mean = battery["mean_ticks_to_converge"]  # None when no schedule converged
    print(f"  mean ticks to converge   {'-' if mean is None else f'{mean:.1f}'}")
    print(
        f"  edits made {battery['edits']}, restarts {battery['restarts']}, late joins "
        f"{battery['late_joins']}, messages sent {battery['messages_sent']}"
    )
    print()
    print_table(figures(battery, baseline))
    for result in failures:
        print(f"\nFAILED seed {result.seed} (loss {result.loss:.2f}): {result.problems[0]}")
        for problem in result.problems[1:]:
            print(f"  {problem}")
        print(f"  replay: {replay_command(result.seed, settings.ticks)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
