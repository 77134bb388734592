"""Every benchmark in one run, and one table: each figure, its target and its same-run ratio.

Runs ``bench controller``, ``bench realtime``, ``bench executor`` and ``bench sync`` one after
the other, each measuring its own baseline in the same run.
"""

from __future__ import annotations

import argparse

import controller
import executor
import realtime
import sync
from figures import Figure, print_table


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench all", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON list of the figures")
    parser.add_argument("--no-stack", action="store_true",
                        help="skip the full-stack runs (lockstep and real time)")
    parser.add_argument("--rows", action="store_true",
                        help="print the executor's and replication's rows before the table")
    parser.add_argument("--realtime-duration", type=float, default=realtime.DEFAULT_DURATION_S,
                        help="wall time of the real-time run [s]")
    args = parser.parse_args()
    rows: list[Figure] = []
    rows += controller.figures(*controller.run(args.no_stack))
    if not args.no_stack:
        rows += realtime.figures(realtime.run(args.realtime_duration))
    executor_rows = executor.run()
    rows += executor.figures(executor_rows)
    sync_rows = sync.run()
    rows += sync.figures(sync_rows)
    if args.rows and not args.json:
        executor.print_rows(executor_rows)
        print()
        sync.print_rows(sync_rows)
        print()
    print_table(rows, as_json=args.json)


if __name__ == "__main__":
    main()
