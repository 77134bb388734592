"""The operator tools' shared options: which network to talk on, and the key to sign with."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from behaviors.link.operator_key import KEY_VARIABLE, OperatorKeyError, default_key_path, load_key
from lcmtypes.connection import lcm_url, operator_link_url


def add_link_options(parser: argparse.ArgumentParser) -> None:
    """``--operator-key FILE`` and ``--robot-network``."""
    parser.add_argument(
        "--operator-key",
        type=Path,
        metavar="FILE",
        help=f"the operator link's key (default ${KEY_VARIABLE}, else {default_key_path()})",
    )
    parser.add_argument(
        "--robot-network",
        action="store_true",
        help="talk on the robot's own network (LCM_DEFAULT_URL), unsigned, for a robot run "
        "with --no-operator-link; by default the operator link (HUMANOID_OPERATOR_LINK_URL)",
    )


def operator_key(args: argparse.Namespace, prog: str) -> bytes | None:
    """The key to sign with: ``--operator-key``, else ``$HUMANOID_OPERATOR_KEY``, else the
    per-user file; None on the robot's network, or when there is none (said on stderr)."""
    if args.robot_network:
        return None
    try:
        return load_key(args.operator_key or default_key_path())
    except OperatorKeyError as error:
        print(f"{prog}: UNKEYED, the robot will refuse every edit: {error}", file=sys.stderr)
        return None


def link_url(args: argparse.Namespace) -> str:
    """The LCM URL to open: the operator link's, or with ``--robot-network`` the robot's."""
    return lcm_url() if args.robot_network else operator_link_url()
