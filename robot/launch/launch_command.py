"""``bin/launch``: start a named set of the stack's processes and supervise them."""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path

from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm, operator_link_url
from robot.launch.launcher import Launcher
from robot.launch.process_sets import (
    DEFAULT_TREE,
    SET_NAMES,
    LaunchError,
    LaunchOptions,
    process_set,
)
from robot.launch.supervisor import Supervisor


def main(argv: list[str] | None = None) -> int:
    """Run bin/launch."""
    parser = argparse.ArgumentParser(
        prog="launch",
        description="Start a named set of processes and supervise them: sim (sim, estimator, "
        "controller, perception, behavior), kinematic (kinematic robot, behavior), operator "
        "(the operator app, on the operator link HUMANOID_OPERATOR_LINK_URL, signing with "
        "HUMANOID_OPERATOR_KEY or the per-user key file). Each process's state is printed from "
        "its heartbeat; one that exits, or whose heartbeat stops for --stale-restart-s though it "
        "runs, is restarted up to --max-restarts times; Ctrl-C or "
        "SIGTERM stops them all, their children included, within 5 s.",
    )
    parser.add_argument("set", metavar="SET", choices=SET_NAMES, help=", ".join(SET_NAMES))
    parser.add_argument("--world", help="sim: the world (flat, door, table)")
    parser.add_argument("--seed", type=int, help="sim: the random seed")
    parser.add_argument("--tree", default=DEFAULT_TREE,
                        help=f"the behavior to host (default {DEFAULT_TREE})")
    parser.add_argument("--record", type=Path, metavar="FILE",
                        help="record the run to FILE (an LCM event log) with bin/record")
    parser.add_argument("--max-restarts", type=int, default=3, metavar="N",
                        help="restarts allowed per process (default 3)")
    parser.add_argument("--stale-restart-s", type=float, default=10.0, metavar="S",
                        help="kill and restart a running process silent this long (default 10;"
                        " more than the 2.5 s after which it is reported stale)")
    args = parser.parse_args(argv)
    if not args.stale_restart_s > 2.5:
        parser.error(f"--stale-restart-s {args.stale_restart_s:g}: must exceed 2.5 s, the time "
                     "after which a silent process is reported stale")
    options = LaunchOptions(args.world, args.seed, args.tree, args.record)
    try:
        specs, notes = process_set(args.set, options)
    except LaunchError as error:
        print(f"launch: {error}", file=sys.stderr)
        return 2
    # the operator set runs where the robot's network may not reach: it watches the link
    url = operator_link_url() if args.set == "operator" else lcm_url()
    try:
        lc = open_lcm(url)
    except LcmUnavailableError as error:
        print(f"launch: {error}", file=sys.stderr)
        return 1
    for note in notes:
        print(f"launch: {note}", flush=True)
    print(f"launch: {args.set}: {', '.join(spec.name for spec in specs)} on {url}", flush=True)
    env = {**os.environ, "LCM_DEFAULT_URL": lcm_url(), "PYTHONUNBUFFERED": "1"}
    env.setdefault("MUJOCO_GL", "egl")
    supervisor = Supervisor(
        specs, max_restarts=args.max_restarts, restart_stale_after_s=args.stale_restart_s
    )
    launcher = Launcher(lc, supervisor, env)
    signal.signal(signal.SIGINT, lambda *_: launcher.stop())
    signal.signal(signal.SIGTERM, lambda *_: launcher.stop())
    launcher.run()
    return 0


if __name__ == "__main__":
    sys.exit(main())
