"""``bin/demo``: check the behavior library, then run the door traversal or other behaviors.

Its main job is the flagship: the simulated humanoid finds a door with its own perception,
works out the door type, opens it and walks through, on the full multi-process stack
(``robot.demo.door_demo``; ``--door`` picks the variant, else ``--seed`` draws it). That stack
runs inside a private network namespace, so its loopback multicast stays in this run.

With ``--tree`` it runs those behaviors instead. The robot is then the dynamic stack (MuJoCo
sim, state estimator, whole-body controller) in one process and in lockstep, or with
``--kinematic`` the kinematic robot; every line says which.
With ``--ui`` the operator app (``bin/operator``) is attached on the operator link. For the door
traversal the app starts first and mirrors the stack's behavior process (bridged to the link as
``bin/behavior`` always is) for the whole run, which stays in lockstep; at the end it stays on
the standing robot until its window is closed, or, on a virtual display or with
``--ui-snapshot``, writes its snapshot while the stack still runs. For ``--tree`` behaviors the
robot gets the operator link bridge and runs in real time; the first behavior waits (a few
seconds at most) for the app to connect, and the behaviors then run one after another on that
one robot, each loaded as an operator would load it (so each starts where the last one left the
robot, unlike without ``--ui``).
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from pathlib import Path

from behaviors.cli import library_demo
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from behaviors.link.operator_key import OperatorKeyError, default_key_path, load_key
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import NODE_TYPES
from lcmtypes.connection import LcmUnavailableError, open_lcm, operator_link_url
from robot.behavior.executor_table import missing_executors
from robot.demo.behavior_demo import SessionFactory, run_behavior
from robot.demo.door_demo import (
    DEFAULT_DETECTOR,
    DoorVariantError,
    parse_variant,
    run_door,
    variant_for_seed,
)
from robot.demo.dynamic_session import DynamicSession
from robot.demo.kinematic_session import KinematicSession
from robot.demo.operator_attachment import OperatorAttachment, OperatorAttachmentError
from robot.demo.robot_session import OperatorLink, RobotSession
from robot.process.private_network import (
    in_private_network,
    private_network_command,
    why_no_private_network,
)
from robot.process.virtual_display import NoVirtualDisplayError
from robot.scenario.door_scenario import DETECTORS
from robot.scenario.scenario_errors import ScenarioError

# the behaviors bin/demo runs with --tree and no name, on either robot
DEFAULT_TREES = ("look/LookAround.json", "gestures/Wave.json", "walk/WalkSquare.json")
TREE_LIMIT_S = 120.0
"""Robot seconds each --tree behavior may take, unless --limit says."""
APP_START_TIMEOUT_S = 120.0
"""How long the operator app may take to start (imports, GL, first frames) [s]."""
APP_CONNECT_TIMEOUT_S = 10.0
"""How long each behavior waits for the app to connect to its robot [s]."""


def main(argv: list[str] | None = None) -> int:
    """Run bin/demo."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(prog="demo", description=__doc__.splitlines()[0])
    parser.add_argument(
        "--door",
        metavar="HINGE,OPENING",
        help="the door variant, e.g. LEFT,PUSH or RIGHT,PULL (default: drawn from --seed)",
    )
    parser.add_argument(
        "--seed", type=int, default=0, help="seed of the door variant and its draws (default 0)"
    )
    parser.add_argument(
        "--detector",
        choices=DETECTORS,
        default=DEFAULT_DETECTOR,
        help=f"where the door traversal's door objects come from (default {DEFAULT_DETECTOR})",
    )
    parser.add_argument(
        "--tree",
        action="append",
        nargs="?",
        const="",
        metavar="NAME",
        help="run behaviors instead of the door traversal (repeatable; --tree alone runs "
        f"{', '.join(DEFAULT_TREES)})",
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
        "--ui",
        action="store_true",
        help="attach the operator app (bin/operator) on the operator link and run in real "
        "time; with no DISPLAY the app runs on a virtual display nobody sees",
    )
    parser.add_argument(
        "--ui-snapshot",
        type=Path,
        metavar="DIR",
        help="with --ui: at the end, the app writes DIR/screenshot.png and DIR/state.json",
    )
    parser.add_argument(
        "--limit",
        type=float,
        help=f"robot seconds each behavior may take (default {TREE_LIMIT_S:g}; the door "
        "traversal's 180)",
    )
    args = parser.parse_args(argv)
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends us quietly
    if args.ui_snapshot is not None and not args.ui:
        parser.error("--ui-snapshot is for --ui")
    door = args.tree is None and not args.explain
    if door and args.kinematic:
        parser.error(
            "--kinematic is for the --tree behaviors: the door traversal needs the dynamic "
            "stack (contact with the door, perception from the sim's camera)"
        )
    try:
        variant = parse_variant(args.door) if args.door else variant_for_seed(args.seed)
    except DoorVariantError as error:
        parser.error(str(error))
    if door and not in_private_network():
        reason = why_no_private_network()
        if reason is None:
            command = [sys.executable, "-m", "robot.demo.demo_command", *argv]
            os.execvp("unshare", private_network_command(command))
        print(
            f"demo: {reason}; the stack's multicast (ttl=0) stays on this host, where other "
            "LCM programs on the same group could hear it"
        )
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
    if door:
        return run_door_demo(args, variant, invalid)
    session: type[RobotSession] = KinematicSession if args.kinematic else DynamicSession
    print(f"robot: {session.description}")
    if not args.ui:
        return run_trees(args, loader, session, session, invalid)
    return run_with_app(args, loader, session, invalid)


def run_door_demo(args: argparse.Namespace, variant: tuple[str, str], invalid: list[str]) -> int:
    """The door traversal: the variant, each event as it comes, and what it came to; with
    ``--ui``, the operator app attached to the stack's operator link for the whole run."""
    hinge, opening = variant
    picked = "--door" if args.door else "drawn from --seed"
    print(f"\n== door/DoorTraversal.json through a {hinge} {opening} door ({picked})", flush=True)
    echo = (lambda line: None) if args.quiet else (lambda line: print(line, flush=True))
    app = None
    if args.ui:
        try:
            app = OperatorAttachment(operator_link().url, args.ui_snapshot)
        except (OperatorKeyError, LcmUnavailableError) as error:
            print(f"demo: --ui needs the operator link: {error}", file=sys.stderr)
            return 2
    status = 1
    try:
        if app is not None:
            start_app(app)
        result = run_door(
            hinge,
            opening,
            args.seed,
            detector=args.detector,
            limit_s=args.limit,
            echo=echo,
            on_end=lambda: end_with_app(app),
        )
        if args.quiet:
            verdict = "through the door" if result.success else "NOT through the door"
            print(f"   {verdict} after {result.robot_time_s:.1f} s of robot time")
        status = 0 if result.success and not invalid else 1
    except ScenarioError as error:
        print(f"demo: {error}", file=sys.stderr)
    except (NoVirtualDisplayError, OperatorAttachmentError) as error:
        print(f"demo: --ui: {error}", file=sys.stderr)
    except KeyboardInterrupt:
        status = 130
    finally:
        if app is not None:
            status = snapshot_status(args, app.stop(), status)
    return status


def operator_link() -> OperatorLink:
    """The operator link of this environment with this user's key, checked to open.

    Raises:
        OperatorKeyError: no usable key file (``bin/operator-key``).
        LcmUnavailableError: the link's URL does not open.
    """
    link = OperatorLink(operator_link_url(), load_key(default_key_path()))
    open_lcm(link.url)
    return link


def start_app(app: OperatorAttachment) -> None:
    """Start the app and wait until it runs (its first heartbeat), saying so."""
    where = app.start()
    print(f"operator app: started on {where}; waiting for its heartbeat", flush=True)
    app.wait_running(APP_START_TIMEOUT_S)
    assert app.process is not None
    print(f"operator app: running (pid {app.process.pid}) on {app.link_url}", flush=True)


def end_with_app(app: OperatorAttachment | None) -> None:
    """At the end of the door traversal, while the stack still runs: on a screen someone sees,
    wait for the app's window to close; else stop the app (it writes its snapshot now)."""
    if app is None:
        return
    if app.snapshot is None and app.virtual_display is None:
        print("\nthe operator app stays on the robot: close its window (or Ctrl-C) to end")
        while app.running():
            time.sleep(0.2)
    app.stop()


def snapshot_status(args: argparse.Namespace, written: bool, status: int) -> int:
    """Say where the app's snapshot is (``--ui-snapshot``); a missing one fails the run."""
    if args.ui_snapshot is None:
        return status
    if written:
        print(f"operator app: snapshot in {args.ui_snapshot}")
        return status
    print(f"demo: the operator app wrote no snapshot in {args.ui_snapshot}")
    return status or 1


def run_with_app(
    args: argparse.Namespace,
    loader: BehaviorFileLoader,
    session: type[RobotSession],
    invalid: list[str],
) -> int:
    """``--ui``: start the operator app, run the behaviors bridged to it, stop it."""
    try:
        link = operator_link()
    except (OperatorKeyError, LcmUnavailableError) as error:
        print(f"demo: --ui needs the operator link: {error}", file=sys.stderr)
        return 2
    app = OperatorAttachment(link.url, args.ui_snapshot)
    last: list[RobotSession] = []
    try:
        start_app(app)

        def attached(root: NodeDefinition) -> RobotSession:
            # one robot for every behavior, so that the app stays with it: a new robot each
            # time would restart robot time, and the app's records of the last one would win
            if last:
                last[0].load(root)
                return last[0]
            robot_session = session(root, operator_link=link)  # type: ignore[call-arg]
            last.append(robot_session)
            if robot_session.wait_for_operator(APP_CONNECT_TIMEOUT_S):
                print("   operator app connected; running in real time", flush=True)
            else:
                print(
                    f"   the operator app did not connect within {APP_CONNECT_TIMEOUT_S:g} s; "
                    "running without it",
                    flush=True,
                )
            return robot_session

        status = run_trees(args, loader, session, attached, invalid)
        if args.ui_snapshot is None and app.virtual_display is None and last:
            print(
                "\nthe operator app stays on the last robot: close its window (or Ctrl-C) to end",
                flush=True,
            )
            while app.running():
                last[0].step()
    except (NoVirtualDisplayError, OperatorAttachmentError) as error:
        print(f"demo: --ui: {error}", file=sys.stderr)
        status = 1
    except KeyboardInterrupt:
        status = 130
    finally:
        snapshot_written = app.stop(*([last[0].step] if last else []))
    return snapshot_status(args, snapshot_written, status)


def run_trees(
    args: argparse.Namespace,
    loader: BehaviorFileLoader,
    session: type[RobotSession],
    factory: SessionFactory,
    invalid: list[str],
) -> int:
    """Run each behavior asked for on a fresh session from ``factory``; print the summary."""
    robot = session.description.split(" (")[0]
    trees = [name for name in args.tree if name] or DEFAULT_TREES
    limit_s = TREE_LIMIT_S if args.limit is None else args.limit
    results = []
    for name in trees:
        try:
            root = loader.load(name).root
        except BehaviorFileError as error:
            print(error)
            return 1
        print(f"\n== {name} on {robot}")
        run = run_behavior(root, limit_s=limit_s, echo=not args.quiet, session_factory=factory)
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
            print(f"   failure: not finished after {limit_s:g} s of robot time (--limit)")
        for line in run.diagnostics:
            print(f"   {run.robot} robot: {line}")
    succeeded = sum(run.succeeded for run in results)
    print(f"\n{succeeded} of {len(results)} behaviors succeeded on {robot.lower()}")
    return 0 if succeeded == len(results) and not invalid else 1


if __name__ == "__main__":
    sys.exit(main())
