"""``bin/mimic-record``: record the robot's whole-body motion from ROBOT_STATE for Mimic."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from lcmtypes import channels
from lcmtypes.connection import LcmUnavailableError, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.motion.mimic_recording import MimicRecorder
from robot.model.robot_description import load_robot_description
from robot.model.robot_frames import RobotFrames, from_state_message


def main(argv: list[str] | None = None) -> int:
    """Run bin/mimic-record."""
    parser = argparse.ArgumentParser(prog="mimic-record", description=__doc__.split(": ", 1)[1])
    parser.add_argument(
        "file",
        type=Path,
        metavar="FILE",
        help="where to write it, e.g. behaviors/library/recordings/nod.json",
    )
    parser.add_argument("--duration", type=float, default=5.0, help="robot seconds to record")
    parser.add_argument("--rate", type=float, default=20.0, help="samples per robot second")
    parser.add_argument(
        "--timeout", type=float, default=5.0, help="host seconds to wait for the first ROBOT_STATE"
    )
    args = parser.parse_args(argv)
    try:
        lc = GuardedEdge(open_lcm())
    except LcmUnavailableError as error:
        print(f"mimic-record: {error}", file=sys.stderr)
        return 1
    robot_frames = RobotFrames(load_robot_description())
    frames = ReferenceFrameTree()
    recorder = MimicRecorder()
    state: dict[str, float] = {"first_s": -1.0, "last_s": -1.0}

    def on_state(channel: str, message: Any) -> None:
        now_s = message.utime / 1e6
        if state["first_s"] < 0:
            state["first_s"] = now_s
        if now_s - state["last_s"] < 1.0 / args.rate or now_s - state["first_s"] > args.duration:
            return
        pelvis_in_world, joints = from_state_message(message)
        robot_frames.update(frames, pelvis_in_world, joints)
        recorder.add(now_s, joints, pelvis_in_world, frames.pose_in_world("MidFeetZUp"))
        state["last_s"] = now_s

    lc.subscribe(channels.ROBOT_STATE, on_state)
    deadline_s = time.monotonic() + args.timeout
    while state["first_s"] < 0 or state["last_s"] - state["first_s"] < args.duration - (
        1.0 / args.rate
    ):
        if state["first_s"] < 0 and time.monotonic() > deadline_s:
            print(
                f"mimic-record: no {channels.ROBOT_STATE} within {args.timeout:g} s",
                file=sys.stderr,
            )
            return 3
        lc.handle_timeout(100)
    recording = recorder.recording()
    recording.save(args.file)
    print(
        f"mimic-record: {len(recording.times_s)} samples over {recording.times_s[-1]:.2f} s "
        f"of {len(recording.joint_names)} joints -> {args.file}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
