"""Development aid: ``bin/behavior`` with the door's scene objects taken from ground truth.

The door scenario starts this instead of ``bin/behavior`` when ``detector=ground_truth_scene``:
the same behavior host, plus ``GroundTruthDoorScene`` fed from GROUND_TRUTH, so manipulation can
be developed before perception fills the scene. Never used outside that scenario option. Like
``bin/behavior`` it bridges the operator link (see ``harness_behavior_host``), so that an
operator app (``bin/demo --ui``) can watch.
"""

from __future__ import annotations

import logging
import sys
from typing import Any

from lcmtypes import channels, ground_truth_t
from robot.behavior.behavior_host import BehaviorHost
from robot.scenario.grasp_miss import MISS_OFFSET_M, GraspMiss
from robot.scenario.ground_truth_door_scene import GroundTruthDoorScene
from robot.scenario.harness_behavior_host import harness_parser, host_tree

LOG = logging.getLogger(__name__)
PROG = "ground-truth-behavior"
DOOR_KEYS = ("hinge", "opening", "width_m", "lever_height_m")


def main(argv: list[str] | None = None) -> int:
    """Host a tree with the ground-truth door scene; returns the exit status."""
    parser = harness_parser(PROG, __doc__)
    parser.add_argument(
        "--door",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="door world parameter: " + ", ".join(DOOR_KEYS),
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="behavior: %(message)s")
    door: dict[str, Any] = dict(pair.split("=", 1) for pair in args.door)
    missing = set(DOOR_KEYS) - set(door)
    unknown = set(door) - set(DOOR_KEYS)
    if unknown:
        print(f"{PROG}: unknown --door {', '.join(sorted(unknown))}", file=sys.stderr)
        return 2
    if missing:
        print(f"{PROG}: --door needs {', '.join(sorted(missing))}", file=sys.stderr)
        return 2
    miss = GraspMiss(args.miss_grasps)
    if miss.grasps:
        door["miss_first_grasp_m"] = MISS_OFFSET_M
    door_scene = GroundTruthDoorScene(door)

    def attach(lc: Any, host: BehaviorHost) -> None:
        decode_failures = 0

        def on_truth(_: str, data: bytes) -> None:
            nonlocal decode_failures
            try:
                truth = ground_truth_t.decode(data)
            except ValueError:
                decode_failures += 1
                LOG.warning("undecodable GROUND_TRUTH dropped (%d so far)", decode_failures)
                return
            # the approach's own checks may fail by design; the miss lasts until the branch fails
            if door_scene.miss_m and not miss.active(host.progress):
                door_scene.clear_miss()
            door_scene.update(host.scene, truth)

        lc.subscribe(channels.GROUND_TRUTH, on_truth)
        LOG.info("door scene from GROUND_TRUTH (development aid, not perception)")

    return host_tree(PROG, args, attach)


if __name__ == "__main__":
    sys.exit(main())
