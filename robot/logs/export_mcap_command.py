"""``bin/export-mcap``: convert an LCM log to MCAP for Foxglove."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from robot.logs.log_replayer import LogReplayError
from robot.logs.mcap_exporter import McapExporter


def main(argv: list[str] | None = None) -> int:
    """Run bin/export-mcap."""
    parser = argparse.ArgumentParser(
        prog="export-mcap",
        description="Convert an LCM event log to MCAP: every channel as JSON with a JSON Schema "
        "generated from the .lcm files, plus Foxglove schemas for the head camera (RawImage), "
        "the point cloud (PointCloud), the robot's link transforms from the estimated state "
        "(FrameTransforms on /tf), the robot's geometry, scene objects and footsteps "
        "(SceneUpdate).",
    )
    parser.add_argument("log", metavar="LOG", type=Path, help="an LCM event log")
    parser.add_argument("out", metavar="OUT.mcap", type=Path, help="the MCAP file to write")
    parser.add_argument("--force", action="store_true", help="overwrite OUT.mcap if it exists")
    args = parser.parse_args(argv)
    if args.out.exists() and not args.force:
        print(f"export-mcap: {args.out} exists; pass --force to overwrite it", file=sys.stderr)
        return 2
    try:
        exporter = McapExporter(args.log, args.out, overwrite=args.force)
    except LogReplayError as error:
        print(f"export-mcap: {error}", file=sys.stderr)
        return 2
    summary = exporter.run()
    print(f"export-mcap: {args.out}")
    for channel, count in sorted(summary.lcm_counts.items()):
        kind = summary.types[channel] or "undecodable bytes"
        bad = summary.undecodable.get(channel, 0)
        print(f"  {channel}: {count} messages ({kind}{f', {bad} undecodable' if bad else ''})")
    for topic, count in sorted(summary.foxglove_counts.items()):
        print(f"  {topic}: {count} Foxglove messages")
    return 0


if __name__ == "__main__":
    sys.exit(main())
