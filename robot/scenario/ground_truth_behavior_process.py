"""Development aid: ``bin/behavior`` with the door's scene objects taken from ground truth.

The door scenario starts this instead of ``bin/behavior`` when ``detector=ground_truth_scene``:
the same behavior host, plus ``GroundTruthDoorScene`` fed from GROUND_TRUTH, so manipulation can
be developed before perception fills the scene. Never used outside that scenario option. Like
``bin/behavior`` it bridges the operator link, with the per-user key, so that an operator app
(``bin/demo --ui``) can watch; without a key it runs unbridged and says so.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import signal
import sys
from pathlib import Path

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from behaviors.link.operator_key import OperatorKeyError
from lcmtypes import channels, ground_truth_t
from lcmtypes.connection import LcmUnavailableError, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.behavior_host import BehaviorHost
from robot.bridge.operator_bridge import OperatorBridge
from robot.scenario.door_scenario import BRANCHES
from robot.scenario.ground_truth_door_scene import GroundTruthDoorScene

LOG = logging.getLogger(__name__)


def main(argv: list[str] | None = None) -> int:
    """Host a tree with the ground-truth door scene; returns the exit status."""
    parser = argparse.ArgumentParser(prog="ground-truth-behavior", description=__doc__)
    parser.add_argument("tree", metavar="TREE", help="a library name or a path")
    parser.add_argument("--events", type=Path, metavar="FILE", help="leaf events as JSON lines")
    parser.add_argument("--automatic-after", type=float, metavar="SECONDS")
    parser.add_argument(
        "--door",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="door world parameter: hinge, opening, width_m, lever_height_m; and "
        "miss_first_grasp_m (the door panel put that far off until a door branch leaf fails)",
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="behavior: %(message)s")
    door = dict(pair.split("=", 1) for pair in args.door)
    missing = {"hinge", "opening", "width_m", "lever_height_m"} - set(door)
    unknown = set(door) - {"hinge", "opening", "width_m", "lever_height_m", "miss_first_grasp_m"}
    if unknown:
        print(
            f"ground-truth-behavior: unknown --door {', '.join(sorted(unknown))}", file=sys.stderr
        )
        return 2
    if missing:
        print(f"ground-truth-behavior: --door needs {', '.join(sorted(missing))}", file=sys.stderr)
        return 2
    try:
        loaded = BehaviorFileLoader(BehaviorLibrary()).load(args.tree)
        lc = open_lcm()
        edge = GuardedEdge(lc)
        bridge: OperatorBridge | None = OperatorBridge.open(edge)
    except OperatorKeyError as error:
        LOG.info("no operator link: %s", error)
        bridge = None
    except (BehaviorFileError, LcmUnavailableError) as error:
        print(f"ground-truth-behavior: {error}", file=sys.stderr)
        return 1
    door_scene = GroundTruthDoorScene(door)
    decode_failures = 0
    with contextlib.ExitStack() as stack:
        events = stack.enter_context(args.events.open("w")) if args.events else None
        host = BehaviorHost(
            edge,
            loaded.root,
            bridge=bridge,
            event_log=events,
            automatic_after_s=args.automatic_after,
        )

        def on_truth(_: str, data: bytes) -> None:
            nonlocal decode_failures
            try:
                truth = ground_truth_t.decode(data)
            except ValueError:
                decode_failures += 1
                LOG.warning("undecodable GROUND_TRUTH dropped (%d so far)", decode_failures)
                return
            # the approach's own checks may fail by design; the miss lasts until the branch fails
            if door_scene.miss_m and any(
                event == "failed" and any(f"/{name}/" in path for name in BRANCHES)
                for _, event, path in host.progress
            ):
                door_scene.clear_miss()
            door_scene.update(host.scene, truth)

        lc.subscribe(channels.GROUND_TRUTH, on_truth)
        LOG.info("door scene from GROUND_TRUTH (development aid, not perception)")
        signal.signal(signal.SIGTERM, lambda *_: host.stop())
        signal.signal(signal.SIGINT, lambda *_: host.stop())
        host.run()
    return 0


if __name__ == "__main__":
    sys.exit(main())
