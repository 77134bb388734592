"""Development aid: ``bin/behavior`` on perception's door objects, with the first grasps missed.

The door scenario starts this instead of ``bin/behavior`` when ``miss_first_grasp`` is set with
a perceiving detector: the scene is perception's, as in any run, and ``GraspMiss`` lowers the
door panel frame the tree derives from it until the given number of grasps have failed, so the
door branch's authored retry (or, past its retries, its safe stop) is exercised on the
perception path. Never used outside that scenario option.
"""

from __future__ import annotations

import logging
import sys

from robot.behavior.behavior_host import BehaviorHost
from robot.scenario.grasp_miss import GraspMiss
from robot.scenario.harness_behavior_host import harness_parser, host_tree

LOG = logging.getLogger(__name__)
PROG = "grasp-miss-behavior"


def main(argv: list[str] | None = None) -> int:
    """Host a tree on perception's scene with the injected grasp miss; returns the exit status."""
    args = harness_parser(PROG, __doc__).parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="behavior: %(message)s")
    miss = GraspMiss(args.miss_grasps)
    LOG.info("the first %d grasps miss (development aid)", miss.grasps)

    def after_tick(host: BehaviorHost) -> None:
        # a door panel frame this tick wrote is lowered before the next tick reads it
        if miss.lower_door_panel(host.context.frames, host.progress):
            LOG.info("door panel frame put %.2f m low (injected grasp miss)", miss.offset_m)

    return host_tree(PROG, args, after_tick=after_tick)


if __name__ == "__main__":
    sys.exit(main())
