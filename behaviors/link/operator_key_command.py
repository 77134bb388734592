"""``bin/operator-key show|new|import``: the operator link's key file of this user."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from behaviors.link.operator_key import (
    KEY_VARIABLE,
    OperatorKeyError,
    default_key_path,
    key_id,
    load_key,
    new_key,
    parse_key,
    write_key,
)


def main(argv: list[str] | None = None) -> int:
    """Run bin/operator-key."""
    parser = argparse.ArgumentParser(
        prog="operator-key",
        description=(
            "Manage the operator link's shared key. The robot (bin/behavior) and every operator "
            "(bin/behavior-client, the operator app) need the same key: make one with new, "
            "print it with show, and import it on the other computers."
        ),
    )
    parser.add_argument(
        "--key-file",
        type=Path,
        metavar="FILE",
        help=f"the key file (default ${KEY_VARIABLE}, else {default_key_path()})",
    )
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("show", help="print the key file, its id and the key to import elsewhere")
    command = commands.add_parser("new", help="make a new random key (readable by you only)")
    command.add_argument("--force", action="store_true", help="replace an existing key")
    command.add_argument(
        "--if-missing", action="store_true", help="do nothing when a key exists (bin/setup)"
    )
    command = commands.add_parser("import", help="store a key printed by show on another computer")
    command.add_argument("key", metavar="HEX", nargs="?", help="the key; read from stdin if absent")
    command.add_argument("--force", action="store_true", help="replace an existing key")
    args = parser.parse_args(argv)
    path = args.key_file or default_key_path()
    try:
        if args.command == "show":
            key = load_key(path)
            print(f"file {path}\nid   {key_id(key)}\nkey  {key.hex()}")
            print(
                "operator-key: the key is a secret: share it only with the robot", file=sys.stderr
            )
            return 0
        if path.exists() and args.command == "new" and args.if_missing:
            load_key(path)  # an existing key must still be a good one
            return 0
        if path.exists() and not args.force:
            print(
                f"operator-key: {path} exists (id {key_id(load_key(path))}); pass --force to "
                "replace it (operators with the old key are then refused)",
                file=sys.stderr,
            )
            return 1
        key = new_key() if args.command == "new" else parse_key(args.key or sys.stdin.read())
        write_key(path, key)
        print(f"operator-key: wrote {path} (id {key_id(key)}), readable by you only")
        return 0
    except OperatorKeyError as error:
        print(f"operator-key: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
