"""The door scenario's development harnesses host the tree as ``bin/behavior`` does, plus an aid.

``ground_truth_behavior_process`` (the door objects from ground truth) and
``grasp_miss_behavior_process`` (perception's objects, with the injected grasp miss) share the
command line and the hosting here; each attaches its aid to the LCM instance and the host.
Like ``bin/behavior`` the host bridges the operator link, with the per-user key, so that an
operator app (``bin/demo --ui``) can watch; without a key it runs unbridged and says so.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import signal
import sys
from collections.abc import Callable
from typing import Any

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from behaviors.link.operator_key import OperatorKeyError
from lcmtypes.connection import LcmUnavailableError, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.behavior_host import BehaviorHost
from robot.bridge.operator_bridge import OperatorBridge

LOG = logging.getLogger(__name__)


def harness_parser(prog: str, description: str) -> argparse.ArgumentParser:
    """The harnesses' common arguments: the tree, the event log, automatic execution, the miss."""
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("tree", metavar="TREE", help="a library name or a path")
    parser.add_argument(
        "--events", type=argparse.FileType("w"), metavar="FILE", help="leaf events as JSON lines"
    )
    parser.add_argument("--automatic-after", type=float, metavar="SECONDS")
    parser.add_argument(
        "--miss-grasps",
        type=int,
        default=0,
        metavar="N",
        help="the first N grasps miss: the door panel put low until N door branch leaves failed",
    )
    return parser


def host_tree(
    prog: str,
    args: argparse.Namespace,
    attach: Callable[[Any, BehaviorHost], None] | None = None,
    after_tick: Callable[[BehaviorHost], None] | None = None,
) -> int:
    """Loads and hosts ``args.tree`` until SIGTERM or SIGINT.

    Args:
        prog: the harness's name, for its messages.
        args: from ``harness_parser``.
        attach: called with the LCM instance and the host before it runs (subscriptions).
        after_tick: called with the host after each tick's local work (the executor's tick).

    Returns the exit status: 1 when the tree does not load or LCM is not there.
    """
    try:
        loaded = BehaviorFileLoader(BehaviorLibrary()).load(args.tree)
        lc = open_lcm()
        edge = GuardedEdge(lc)
        bridge: OperatorBridge | None = OperatorBridge.open(edge)
    except OperatorKeyError as error:
        LOG.info("no operator link: %s", error)
        bridge = None
    except (BehaviorFileError, LcmUnavailableError) as error:
        print(f"{prog}: {error}", file=sys.stderr)
        return 1
    with contextlib.ExitStack() as stack:
        events = stack.enter_context(args.events) if args.events else None
        host = BehaviorHost(
            edge,
            loaded.root,
            bridge=bridge,
            event_log=events,
            automatic_after_s=args.automatic_after,
        )
        if attach is not None:
            attach(lc, host)
        if after_tick is not None:
            tick = host.loop.local_work
            assert tick is not None

            def tick_then_aid(replica: Any) -> None:
                tick(replica)
                after_tick(host)

            host.loop.local_work = tick_then_aid
        signal.signal(signal.SIGTERM, lambda *_: host.stop())
        signal.signal(signal.SIGINT, lambda *_: host.stop())
        host.run()
    return 0
