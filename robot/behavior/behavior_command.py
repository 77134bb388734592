"""``bin/behavior``: host the robot replica of a behavior tree and sync it at 30 Hz."""

from __future__ import annotations

import argparse
import contextlib
import logging
import signal
import sys
from pathlib import Path

from behaviors.cli.outline import outline
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from lcmtypes.connection import LcmUnavailableError, open_lcm
from robot.behavior.behavior_host import BehaviorHost


def main(argv: list[str] | None = None) -> int:
    """Run bin/behavior."""
    parser = argparse.ArgumentParser(prog="behavior", description=__doc__.split(": ", 1)[1])
    parser.add_argument(
        "tree", metavar="TREE", help="a library name such as door/DoorTraversal.json, or a path"
    )
    parser.add_argument("--library", type=Path, metavar="DIR", help="library root")
    parser.add_argument("--rate", type=float, default=30.0, help="sync rate [Hz]")
    parser.add_argument("--duration", type=float, help="stop after this many seconds")
    parser.add_argument(
        "--events",
        type=Path,
        metavar="FILE",
        help="also write each leaf event to FILE as a JSON line (robot time, event, path)",
    )
    parser.add_argument(
        "--automatic-after",
        type=float,
        metavar="SECONDS",
        help="turn automatic execution on at this robot time (default: an operator does)",
    )
    parser.add_argument(
        "--dry-run",
        action="store_true",
        help="load and check the tree, print it, and exit without LCM",
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="behavior: %(message)s")
    try:
        loaded = BehaviorFileLoader(BehaviorLibrary(args.library)).load(args.tree)
    except BehaviorFileError as error:
        print(error, file=sys.stderr)
        return 1
    for warning in loaded.warnings:
        print(warning, file=sys.stderr)
    if args.dry_run:
        print("\n".join(outline(loaded.root, details=False)))
        return 0
    try:
        lc = open_lcm()
    except LcmUnavailableError as error:
        print(f"behavior: {error}", file=sys.stderr)
        return 1
    with contextlib.ExitStack() as stack:
        events = stack.enter_context(args.events.open("w")) if args.events else None
        host = BehaviorHost(
            lc,
            loaded.root,
            rate_hz=args.rate,
            event_log=events,
            automatic_after_s=args.automatic_after,
        )
        signal.signal(signal.SIGTERM, lambda *_: host.stop())
        signal.signal(signal.SIGINT, lambda *_: host.stop())
        host.run(args.duration)
    return 0


if __name__ == "__main__":
    sys.exit(main())
