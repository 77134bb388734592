"""Every benchmark in one run, and one table: each figure, its target and its same-run ratio.

Runs ``bench controller``, ``bench executor`` and ``bench sync`` in this process, one after
the other, each measuring its own baseline in the same run.
"""

from __future__ import annotations

import argparse

import controller
import executor
import sync
from figures import Figure, print_table


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench all", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON list of the figures")
    parser.add_argument("--no-stack", action="store_true", help="skip the full-stack run")
    args = parser.parse_args()
    rows: list[Figure] = []
    rows += controller.figures(*controller.run(args.no_stack))
    rows += executor.figures(executor.run())
    rows += sync.figures(sync.run())
    print_table(rows, as_json=args.json)


if __name__ == "__main__":
    main()
