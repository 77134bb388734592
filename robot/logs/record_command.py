"""``bin/record``: record the stack's LCM traffic to a standard event log with a JSON sidecar."""

from __future__ import annotations

import argparse
import logging
import re
import signal
import sys
import time
from pathlib import Path

from lcmtypes.build import find_lcm_tools
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from robot.logs.git_revision import git_revision
from robot.logs.log_recorder import LogRecorder
from robot.logs.log_sidecar import LogSidecar


def main(argv: list[str] | None = None) -> int:
    """Run bin/record."""
    parser = argparse.ArgumentParser(
        prog="record",
        description="Record LCM traffic with LCM's own lcm-logger (a log lcm-logplayer and "
        "lcm.EventLog read) and write FILE.json beside it: start and stop time, git revision, "
        "processes heard on HEARTBEAT, and the robot replica's id. Stop with Ctrl-C or SIGTERM.",
    )
    parser.add_argument("file", metavar="FILE", type=Path, help="the event log to write")
    parser.add_argument(
        "--channels", default=".*", metavar="REGEX", help="channels to record (default: all)"
    )
    parser.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    parser.add_argument("--duration", type=float, help="stop after this many seconds")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="record: %(message)s")
    try:
        re.compile(args.channels)
    except re.error as error:
        print(f"record: --channels {args.channels!r} is not a regular expression ({error})",
              file=sys.stderr)
        return 2
    if args.file.exists() and not args.force:
        print(f"record: {args.file} exists; pass --force to overwrite it", file=sys.stderr)
        return 2
    if not args.file.parent.is_dir():
        print(f"record: no folder {args.file.parent} for {args.file}", file=sys.stderr)
        return 2
    url = lcm_url()
    try:
        lc = open_lcm(url)
    except LcmUnavailableError as error:
        print(f"record: {error}", file=sys.stderr)
        return 1
    sidecar = LogSidecar(
        log_file=args.file.name,
        started_s=time.time(),
        git_revision=git_revision(),
        channels=args.channels,
        lcm_url=url,
    )
    recorder = LogRecorder(lc, find_lcm_tools().lcm_logger, args.file, sidecar)
    signal.signal(signal.SIGINT, lambda *_: recorder.stop())
    signal.signal(signal.SIGTERM, lambda *_: recorder.stop())
    print(f"record: recording {args.channels} from {url} to {args.file}", flush=True)
    status = recorder.run(args.duration)
    print(
        f"record: stopped; {args.file} and {LogSidecar.path_for(args.file)} "
        f"({len(sidecar.processes)} processes, robot {sidecar.robot_ids or 'none'})",
        flush=True,
    )
    return status


if __name__ == "__main__":
    sys.exit(main())
