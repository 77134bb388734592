"""``bin/replay``: play an LCM log onto LCM, with speed, a time window, looping and a filter."""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from robot.logs.log_replayer import LogReplayer, LogReplayError, ReplayWindow, open_log


def main(argv: list[str] | None = None) -> int:
    """Run bin/replay."""
    parser = argparse.ArgumentParser(
        prog="replay",
        description="Play an LCM event log onto LCM at its recorded pace. A replayed "
        "BEHAVIOR_TREE shows in bin/behavior-client watch as it was.",
    )
    parser.add_argument("file", metavar="FILE", type=Path, help="an LCM event log")
    parser.add_argument("--speed", type=float, default=1.0, help="playback speed (default 1)")
    parser.add_argument("--start", type=float, default=0.0, metavar="S",
                        help="begin S seconds after the log's first event")
    parser.add_argument("--end", type=float, metavar="S",
                        help="stop S seconds after the log's first event")
    parser.add_argument("--loop", action="store_true", help="start over when the end is reached")
    parser.add_argument("--channels", default=".*", metavar="REGEX",
                        help="play only channels matching REGEX in full")
    args = parser.parse_args(argv)
    try:
        window = ReplayWindow(args.start, args.end, args.speed, args.channels)
        log = open_log(args.file)
    except LogReplayError as error:
        print(f"replay: {error}", file=sys.stderr)
        return 2
    url = lcm_url()
    try:
        lc = open_lcm(url)
    except LcmUnavailableError as error:
        print(f"replay: {error}", file=sys.stderr)
        return 1
    replayer = LogReplayer(lc, log, window, loop=args.loop)
    signal.signal(signal.SIGINT, lambda *_: replayer.stop())
    signal.signal(signal.SIGTERM, lambda *_: replayer.stop())
    print(f"replay: {args.file} onto {url}", flush=True)
    published = replayer.run()
    print(f"replay: {published} messages in {replayer.passes} passes", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
