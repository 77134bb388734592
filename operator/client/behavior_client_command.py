"""``bin/behavior-client``: a headless operator replica to show, edit, stop and watch the tree."""

from __future__ import annotations

import argparse
import json
import logging
import signal
import sys
import time
from collections.abc import Callable
from pathlib import Path

from operator_ui.client.behavior_client import BehaviorClient
from operator_ui.client.link_options import add_link_options, link_url, operator_key
from operator_ui.client.tree_printer import changes, node_lines, scene_lines, tree_lines, view

from behaviors.errors import StackError
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.registry.node_registry import by_json_type
from lcmtypes.channels import BEHAVIOR_TREE
from lcmtypes.connection import LcmUnavailableError, open_lcm

NO_ROBOT = 3
REFUSED = 4


def refusal_lines(client: BehaviorClient) -> list[str]:
    """What the robot's bridge says it refuses from this client, one line per reason."""
    return [
        f"the robot refuses this operator: {r.count} {r.channel} messages {r.reason} "
        f"({r.last_detail})"
        for r in client.link.refusals()
    ]


def _confirm(client: BehaviorClient, done: Callable[[], bool], what: str, timeout_s: float) -> int:
    if client.loop.run_until(done, timeout_s):
        print(f"{what}: the robot shows it")
        return 0
    refused = refusal_lines(client)
    if refused:
        for line in refused:
            print(f"behavior-client: {what}, but {line}", file=sys.stderr)
        return REFUSED
    print(
        f"behavior-client: {what}, but the robot did not show it within {timeout_s:g} s",
        file=sys.stderr,
    )
    return 1


def _json_value(text: str) -> object:
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        raise StackError(
            f"VALUE {text!r} is not JSON; write numbers as 20.0, booleans as true, "
            "and strings in double quotes inside single quotes: '\"Chest\"'"
        ) from None


def _definition(args: argparse.Namespace) -> object:
    """The definition a command adds: a loaded file, or a new node of a type."""
    if args.file:
        return BehaviorFileLoader(BehaviorLibrary(args.library)).load(args.file).root
    row = by_json_type(args.type)
    return row.definition_class(name=args.name or args.type.removesuffix("Definition"))


def run(args: argparse.Namespace, client: BehaviorClient) -> int:
    """Carry out one subcommand on a connected client."""
    timeout_s = args.timeout
    if args.command == "show":
        if args.node_path is not None:
            print("\n".join(node_lines(client.replica, args.node_path)))
            return 0
        print("\n".join(tree_lines(client.replica) + scene_lines(client.scene)))
        return 0
    if args.command == "watch":
        end_s = None if args.duration is None else time.monotonic() + args.duration
        stopped: list[bool] = []
        signal.signal(signal.SIGINT, lambda *_: stopped.append(True))
        signal.signal(signal.SIGTERM, lambda *_: stopped.append(True))
        shown = [view(client.replica)]
        print("\n".join(tree_lines(client.replica)), flush=True)

        def print_changes() -> None:
            after = view(client.replica)
            for line in changes(shown[0], after):
                print(line, flush=True)
            shown[0] = after

        def merge_now(_: object) -> None:
            # each snapshot merged and shown as it comes: a watcher behind by a few robot ticks
            # would otherwise merge them into one view, and a flag set for one tick only (the
            # next leaf as it starts) would never show
            client.replica.apply_received(client.loop.monotonic())
            print_changes()

        client.link.snapshot_listeners.append(merge_now)
        while not stopped and (end_s is None or time.monotonic() < end_s):
            client.loop.step()
            print_changes()
        return 0
    if args.command == "set":
        check = client.set_field(args.node_path, args.field, _json_value(args.value))
        return _confirm(client, check, f"set {args.node_path} {args.field}", timeout_s)
    if args.command == "insert":
        check = client.insert(_definition(args), args.parent_path, args.index)  # type: ignore[arg-type]
        return _confirm(client, check, f"inserted under {args.parent_path}", timeout_s)
    if args.command == "delete":
        return _confirm(
            client, client.delete(args.node_path), f"deleted {args.node_path}", timeout_s
        )
    if args.command == "move":
        check = client.move(args.node_path, args.parent_path, args.index)
        return _confirm(
            client, check, f"moved {args.node_path} under {args.parent_path}", timeout_s
        )
    if args.command == "stop":
        if not client.loop.run_until(client.heard_by_robot, timeout_s):
            print(
                f"behavior-client: the robot did not answer this client within {timeout_s:g} s; "
                "nothing was sent",
                file=sys.stderr,
            )
            return 1
        status = _confirm(client, client.stop(), "stopped execution", timeout_s)
        if status == 0 and client.replica.tree is not None:
            logs = client.replica.tree.root.recent_log_messages
            if logs:
                print(f"robot: {logs[-1]['message']}")
        return status
    if args.command == "load":
        definition = BehaviorFileLoader(BehaviorLibrary(args.library)).load(args.file).root
        if args.under is None:
            return _confirm(
                client, client.replace_root(definition), f"loaded {args.file}", timeout_s
            )
        index = args.index if args.index is not None else len(client.find(args.under).children)
        return _confirm(
            client,
            client.insert(definition, args.under, index),
            f"loaded {args.file} under {args.under}",
            timeout_s,
        )
    raise AssertionError(args.command)


def parser() -> argparse.ArgumentParser:
    """The command line of bin/behavior-client."""
    top = argparse.ArgumentParser(prog="behavior-client", description=__doc__.split(": ", 1)[1])
    top.add_argument(
        "--timeout",
        type=float,
        default=5.0,
        help="seconds to wait for the robot and for it to show an edit",
    )
    top.add_argument("--library", type=Path, metavar="DIR", help="library root for FILE names")
    add_link_options(top)
    commands = top.add_subparsers(dest="command", required=True)
    node_help = "/ then the names below the root joined by /, e.g. '/Approach door/Head up'"
    command = commands.add_parser(
        "show", help="print the robot's tree with each node's status, or one node's fields"
    )
    command.add_argument(
        "node_path",
        metavar="NODE_PATH",
        nargs="?",
        help=f"print this node's fields and status: {node_help}",
    )
    command = commands.add_parser("watch", help="print changes as they arrive")
    command.add_argument("--duration", type=float, help="stop after this many seconds")
    command = commands.add_parser("set", help="edit a definition field or a root execution field")
    command.add_argument("node_path", metavar="NODE_PATH", help=node_help)
    command.add_argument("field", metavar="FIELD", help="JSON field name, e.g. pitchInDegrees")
    command.add_argument("value", metavar="VALUE", help="a JSON value, e.g. 20.0")
    command = commands.add_parser("insert", help="add a node of a type, or a file's subtree")
    command.add_argument("parent_path", metavar="PARENT_PATH", help=node_help)
    command.add_argument("index", type=int, metavar="INDEX", help="position among the children")
    what = command.add_mutually_exclusive_group(required=True)
    what.add_argument("--type", help="a node type, e.g. WaitActionDefinition")
    what.add_argument("--file", help="a behavior file to insert as a subtree")
    command.add_argument("--name", help="the new node's name (with --type)")
    command = commands.add_parser("delete", help="delete a node and its subtree")
    command.add_argument("node_path", metavar="NODE_PATH", help=node_help)
    command = commands.add_parser("move", help="move a node under another, at an index")
    command.add_argument("node_path", metavar="NODE_PATH", help=node_help)
    command.add_argument("parent_path", metavar="PARENT_PATH", help=node_help)
    command.add_argument(
        "index",
        type=int,
        metavar="INDEX",
        help="position among the new parent's children, counted before the move",
    )
    commands.add_parser(
        "stop",
        help="stop every executing leaf (each cancels what it commanded) and pause: automatic "
        "execution off, the next leaf the first one stopped",
    )
    command = commands.add_parser("load", help="replace the tree with a file, or add it")
    command.add_argument("file", metavar="FILE", help="library name or path")
    command.add_argument("--under", metavar="PARENT_PATH", help="add as a subtree here instead")
    command.add_argument("--index", type=int, help="position under PARENT_PATH (default: last)")
    return top


def main(argv: list[str] | None = None) -> int:
    """Run bin/behavior-client."""
    args = parser().parse_args(argv)
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends us quietly
    logging.basicConfig(level=logging.WARNING, format="behavior-client: %(message)s")
    key = operator_key(args, "behavior-client")
    url = link_url(args)
    try:
        lc = open_lcm(url)
    except LcmUnavailableError as error:
        print(f"behavior-client: {error}", file=sys.stderr)
        return 1
    client = BehaviorClient(lc, key=key)
    if not client.wait_for_robot(args.timeout):
        refused = refusal_lines(client)
        if refused:
            for line in refused:
                print(f"behavior-client: {line}", file=sys.stderr)
            return REFUSED
        print(
            f"behavior-client: no robot answered on {BEHAVIOR_TREE} within {args.timeout:g} s "
            f"(LCM {url}); is bin/behavior running, with the same "
            + ("LCM_DEFAULT_URL?" if args.robot_network else "HUMANOID_OPERATOR_LINK_URL?"),
            file=sys.stderr,
        )
        return NO_ROBOT
    try:
        return run(args, client)
    except StackError as error:
        print(f"behavior-client: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
