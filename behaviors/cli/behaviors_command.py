"""``bin/behaviors``: validate, show, format, and list the node types of behavior files."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from behaviors.cli.outline import outline
from behaviors.io.behavior_file_loader import BehaviorFileLoader, LoadedBehavior
from behaviors.io.behavior_file_saver import render_files, write_atomically
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from behaviors.registry.node_registry import NODE_TYPES


def _load(loader: BehaviorFileLoader, name: str) -> LoadedBehavior | None:
    try:
        return loader.load(name)
    except BehaviorFileError as error:
        for problem in error.problems:
            print(problem)
        return None


def validate(args: argparse.Namespace, loader: BehaviorFileLoader) -> int:
    """Exit 0 when every file loads; print one line per problem."""
    failed = 0
    for name in args.files:
        loaded = _load(loader, name)
        if loaded is None:
            failed += 1
            continue
        for warning in loaded.warnings:
            print(warning)
        nodes = sum(1 for _ in loaded.root.walk())
        print(
            f"{name}: valid ({nodes} nodes from {len(loaded.files)} file"
            f"{'s' if len(loaded.files) != 1 else ''}, {len(loaded.warnings)} warnings)"
        )
    return 1 if failed else 0


def show(args: argparse.Namespace, loader: BehaviorFileLoader) -> int:
    """Print the tree as an outline."""
    loaded = _load(loader, args.file)
    if loaded is None:
        return 1
    print("\n".join(outline(loaded.root, details=not args.brief)))
    return 0


def format_files(args: argparse.Namespace, loader: BehaviorFileLoader) -> int:
    """Rewrite files in canonical form; with --check, exit 1 where a file would change."""
    status = 0
    for name in args.files:
        loaded = _load(loader, name)
        if loaded is None:
            status = 2
            continue
        path = loader.library.resolve(name)
        for target, text in render_files(loaded.root, path, loader.library).items():
            current = target.read_text(encoding="utf-8") if target.is_file() else None
            if current == text:
                continue
            if args.check:
                print(f"{target}: would be reformatted")
                status = max(status, 1)
            else:
                write_atomically(target, text)
                print(f"{target}: reformatted")
    return status


def types(args: argparse.Namespace, loader: BehaviorFileLoader) -> int:
    """List every registered node type."""
    print(f"{'byte':>4}  {'JSON type':<34} {'kind':<7} {'fields':>6}  stem")
    for row in NODE_TYPES:
        kind = "leaf" if row.is_leaf else "control"
        fields = len(row.definition_class.specs)
        print(f"{row.type_byte:>4}  {row.json_type:<34} {kind:<7} {fields:>6}  {row.stem}")
    return 0


def parser() -> argparse.ArgumentParser:
    """The command line of bin/behaviors."""
    top = argparse.ArgumentParser(prog="behaviors", description=__doc__.split(":")[1].strip())
    commands = top.add_subparsers(dest="command", required=True)
    library = argparse.ArgumentParser(add_help=False)
    library.add_argument(
        "--library",
        type=Path,
        metavar="DIR",
        help="library root for FILE names and file references (default: behaviors/library)",
    )
    file_help = "a library name such as door/DoorTraversal.json, or a path"
    every = "; none: every file of the library"
    command = commands.add_parser("validate", parents=[library], help="check behavior files")
    command.add_argument("files", nargs="*", metavar="FILE", help=file_help + every)
    command.set_defaults(run=validate)
    command = commands.add_parser("show", parents=[library], help="print a tree as an outline")
    command.add_argument("file", metavar="FILE", help=file_help)
    command.add_argument("--brief", action="store_true", help="names and types only")
    command.set_defaults(run=show)
    command = commands.add_parser("format", parents=[library], help="rewrite in canonical form")
    command.add_argument("files", nargs="*", metavar="FILE", help=file_help + every)
    command.add_argument(
        "--check", action="store_true", help="change nothing; exit 1 where a file would change"
    )
    command.set_defaults(run=format_files)
    command = commands.add_parser("types", parents=[library], help="list the node types")
    command.set_defaults(run=types)
    return top


def main(argv: list[str] | None = None) -> int:
    """Run bin/behaviors."""
    args = parser().parse_args(argv)
    loader = BehaviorFileLoader(BehaviorLibrary(args.library))
    if getattr(args, "files", None) == []:
        args.files = loader.library.files()
    return int(args.run(args, loader))


if __name__ == "__main__":
    sys.exit(main())
