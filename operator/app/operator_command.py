"""``bin/operator``: the operator app, with a docked layout, on the live replica."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import sys
from pathlib import Path

from operator_ui.app.layout_files import LayoutFiles
from operator_ui.app.operator_app import NoDisplayError, OperatorApp
from operator_ui.client.link_options import add_link_options, link_url, operator_key

from behaviors.io.behavior_library import BehaviorLibrary
from lcmtypes.connection import LcmUnavailableError, open_lcm

DEFAULT_SNAPSHOT_AFTER_S = 2.0
# with --snapshot and --select: how much longer the app waits for the robot's tree [s]
SELECT_TIMEOUT_S = 60.0


def parser() -> argparse.ArgumentParser:
    """The command line of bin/operator."""
    top = argparse.ArgumentParser(prog="operator", description=__doc__.split(": ", 1)[1])
    top.add_argument(
        "--layout",
        type=Path,
        metavar="FILE",
        help="the layout file (default: the per-user file, made from the default layout)",
    )
    top.add_argument("--library", type=Path, metavar="DIR", help="the behavior library folder")
    add_link_options(top)
    top.add_argument(
        "--snapshot",
        type=Path,
        metavar="DIR",
        help="run like a user would, then write DIR/screenshot.png and DIR/state.json and exit",
    )
    top.add_argument(
        "--after",
        type=float,
        metavar="SECONDS",
        default=DEFAULT_SNAPSHOT_AFTER_S,
        help=f"with --snapshot: run this long first (default {DEFAULT_SNAPSHOT_AFTER_S:g} s)",
    )
    top.add_argument(
        "--log",
        type=Path,
        metavar="FILE",
        help="open a recorded LCM log in the timeline panel (bin/record)",
    )
    top.add_argument(
        "--log-at",
        type=float,
        metavar="SECONDS",
        default=0.0,
        help="with --log: show the log at this time from its start",
    )
    top.add_argument(
        "--select",
        metavar="NODE_PATH",
        help="select this node once the tree is here (e.g. '/Approach door/Head up'); with "
        f"--snapshot, the snapshot waits for it up to {SELECT_TIMEOUT_S:g} s after --after",
    )
    return top


def main(argv: list[str] | None = None) -> int:
    """Run bin/operator."""
    args = parser().parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="operator: %(message)s")
    if args.after < 0:
        print("operator: --after must be at least 0 seconds", file=sys.stderr)
        return 2
    key = operator_key(args, "operator")
    try:
        lc = open_lcm(link_url(args))
    except LcmUnavailableError as error:
        print(f"operator: {error}", file=sys.stderr)
        return 1
    library = BehaviorLibrary(args.library)
    if not library.root.is_dir():
        print(f"operator: --library {args.library} is not a folder", file=sys.stderr)
        return 2
    command = [sys.executable, "-m", "operator_ui.app.operator_command", *(argv or sys.argv[1:])]
    app = OperatorApp(
        lc,
        library,
        LayoutFiles(args.layout),
        restart=lambda: os.execv(command[0], command),
        key=key,
    )
    try:
        app.build()
    except NoDisplayError as error:
        print(f"operator: {error}", file=sys.stderr)
        return 2
    if args.log is not None and not args.log.is_file():
        app.teardown()
        print(f"operator: --log {args.log}: no such file", file=sys.stderr)
        return 2
    stopping: list[bool] = []
    signal.signal(signal.SIGTERM, lambda *_: stopping.append(True))
    signal.signal(signal.SIGINT, lambda *_: stopping.append(True))
    try:
        if args.log is not None:
            app.timeline_panel.open(args.log)
            app.timeline_panel.seek(args.log_at)
        if args.select:
            app.select_when_synced(args.select)
        if args.snapshot is not None:
            app.run(args.after, stop=lambda: bool(stopping))
            if args.select:  # the snapshot is of the selected node in the robot's whole tree
                app.run(
                    SELECT_TIMEOUT_S, stop=lambda: bool(stopping) or not app.selection_pending()
                )
            app.snapshot(args.snapshot)
        else:
            app.run(stop=lambda: bool(stopping))
    finally:
        app.teardown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
