"""``bin/behavior``: host the robot replica of a tree, sync it at 30 Hz, bridge the operators."""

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
from behaviors.link.operator_key import KEY_VARIABLE, OperatorKeyError, default_key_path
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm, operator_link_url
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.behavior_host import BehaviorHost
from robot.bridge.operator_bridge import OperatorBridge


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
        "--operator-key",
        type=Path,
        metavar="FILE",
        help=f"the operator link's key file (default ${KEY_VARIABLE}, else {default_key_path()})",
    )
    parser.add_argument(
        "--no-operator-link",
        action="store_true",
        help="no bridge: operators must be on the robot's own network (unauthenticated)",
    )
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
        edge = GuardedEdge(open_lcm())
        bridge = None if args.no_operator_link else OperatorBridge.open(edge, args.operator_key)
    except OperatorKeyError as error:
        print(f"behavior: {error} (or run with --no-operator-link)", file=sys.stderr)
        return 2
    except LcmUnavailableError as error:
        print(f"behavior: {error}", file=sys.stderr)
        return 1
    if bridge is not None:
        print(
            f"behavior: robot network {lcm_url()}; operator link {operator_link_url()} "
            f"(key {bridge.verifier.key_id})",
            flush=True,
        )
    with contextlib.ExitStack() as stack:
        events = stack.enter_context(args.events.open("w")) if args.events else None
        host = BehaviorHost(
            edge,
            loaded.root,
            rate_hz=args.rate,
            bridge=bridge,
            event_log=events,
            automatic_after_s=args.automatic_after,
        )
        signal.signal(signal.SIGTERM, lambda *_: host.stop())
        signal.signal(signal.SIGINT, lambda *_: host.stop())
        host.run(args.duration)
    return 0


if __name__ == "__main__":
    sys.exit(main())
