"""``bin/demo``: check the behavior library, then run behaviors on the simulated robot.

The robot is the dynamic stack (MuJoCo sim, state estimator, whole-body controller) in one
process and in lockstep, or with ``--kinematic`` the kinematic robot; every line says which.
"""

from __future__ import annotations

import argparse
import signal
import sys

from behaviors.cli import library_demo
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from behaviors.registry.node_registry import NODE_TYPES
from robot.behavior.executor_table import missing_executors
from robot.demo.behavior_demo import run_behavior
from robot.demo.dynamic_session import DynamicSession
from robot.demo.kinematic_session import KinematicSession
from robot.demo.robot_session import RobotSession

# the behaviors bin/demo runs by default, on either robot
DEFAULT_TREES = ("look/LookAround.json", "gestures/Wave.json", "walk/WalkSquare.json")


def main(argv: list[str] | None = None) -> int:
    """Run bin/demo."""
    parser = argparse.ArgumentParser(prog="demo", description=__doc__.splitlines()[0])
    parser.add_argument(
        "--tree",
        action="append",
        metavar="NAME",
        help=f"a behavior to run (repeatable; default: {', '.join(DEFAULT_TREES)})",
    )
    parser.add_argument(
        "--kinematic",
        action="store_true",
        help="run on the kinematic robot instead of the dynamic stack",
    )
    parser.add_argument("--library", help="library folder (default behaviors/library)")
    parser.add_argument("--quiet", action="store_true", help="only the summary of each run")
    parser.add_argument(
        "--explain",
        action="store_true",
        help="print every library tree as an outline (and with --plans, what "
        "each leaf commands), and run nothing",
    )
    parser.add_argument("--plans", action="store_true", help="with --explain: the leaf plans")
    parser.add_argument(
        "--limit", type=float, default=120.0, help="robot seconds each behavior may take"
    )
    args = parser.parse_args(argv)
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends us quietly
    if args.explain:
        extra = ["--library", args.library] if args.library else []
        return library_demo.main(extra + (["--plans"] if args.plans else []))
    library = BehaviorLibrary(args.library)
    loader = BehaviorFileLoader(library)
    names = library.files()
    invalid = []
    for name in names:
        try:
            loader.load(name)
        except BehaviorFileError as error:
            invalid.append(str(error))
    missing = missing_executors()
    print(
        f"behavior library: {len(names) - len(invalid)} of {len(names)} files valid; "
        f"executors for {len(NODE_TYPES) - len(missing)} of {len(NODE_TYPES)} node types"
        + (
            f" (not yet: {', '.join(name.removesuffix('Definition') for name in missing)})"
            if missing
            else ""
        )
    )
    for problem in invalid:
        print(problem)
    session: type[RobotSession] = KinematicSession if args.kinematic else DynamicSession
    robot = session.description.split(" (")[0]
    print(f"robot: {session.description}")
    trees = args.tree or DEFAULT_TREES
    results = []
    for name in trees:
        try:
            root = loader.load(name).root
        except BehaviorFileError as error:
            print(error)
            return 1
        print(f"\n== {name} on {robot}")
        run = run_behavior(root, limit_s=args.limit, echo=not args.quiet, session_factory=session)
        results.append(run)
        verdict = "succeeded" if run.succeeded else "FAILED"
        print(
            f"   {verdict} ({run.robot}): {run.started} leaf starts over {run.leaves} leaves in "
            f"{run.robot_time_s:.1f} s of robot time ({run.wall_time_s:.1f} s on this host, "
            f"real-time factor {run.real_time_factor:.2f}; set-up {run.setup_time_s:.1f} s)"
        )
        for failure in run.failures:
            print(f"   failure: {failure}")
        if run.timed_out:
            print(f"   failure: not finished after {args.limit:g} s of robot time (--limit)")
        for line in run.diagnostics:
            print(f"   {run.robot} robot: {line}")
    succeeded = sum(run.succeeded for run in results)
    print(f"\n{succeeded} of {len(results)} behaviors succeeded on {robot.lower()}")
    return 0 if succeeded == len(results) and not invalid else 1


if __name__ == "__main__":
    sys.exit(main())
