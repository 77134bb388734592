"""``bin/demo`` at this stage of the stack: load, check and explain the whole behavior library.

For every library file it validates the tree (and the files it references), builds the runtime
tree of states, carries every node through its LCM payload and back, and prints the tree with
what each leaf would command and what it waits for.
"""

from __future__ import annotations

import argparse
import sys

from behaviors.cli.outline import outline, short_type, summarize
from behaviors.io.behavior_file_loader import BehaviorFileLoader, LoadedBehavior
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.node_references import waited_leaf


def payload_round_trip(tree: BehaviorTree) -> int:
    """Encode every node's full payload, decode it, check it; return the bytes it took."""
    total = 0
    for state in tree:
        message = state.to_lcm()
        data = message.encode()
        total += len(data)
        decoded = type(message).decode(data)
        copy = type(state.definition).from_lcm(decoded.definition)
        if copy.values() != state.definition.values():
            raise AssertionError(f"'{state.name}' changed in its LCM round trip")
    return total


def leaf_plan(loaded: LoadedBehavior) -> list[str]:
    """One line per leaf in execution order: what it commands and what it waits for."""
    lines = []
    leaves = list(loaded.root.leaves())
    index_of = {id(leaf): number for number, leaf in enumerate(leaves, 1)}
    for number, leaf in enumerate(leaves, 1):
        waited = waited_leaf(loaded.root, leaf)
        waits = f"after #{index_of[id(waited)]}" if waited is not None else "starts at once"
        summary = summarize(leaf)
        lines.append(
            f"  {number:3d}. {leaf.name} [{short_type(leaf)}] ({waits})"
            + (f": {summary}" if summary else "")
        )
    return lines


def main(argv: list[str] | None = None) -> int:
    """Run the library demo."""
    parser = argparse.ArgumentParser(prog="demo", description=__doc__.splitlines()[0])
    parser.add_argument("--library", help="library folder (default behaviors/library)")
    parser.add_argument(
        "--plans",
        action="store_true",
        help="also list every leaf in execution order with what it commands",
    )
    args = parser.parse_args(argv)
    library = BehaviorLibrary(args.library)
    loader = BehaviorFileLoader(library)
    used_types: set[str] = set()
    referenced: set[str] = set()
    loaded_files: dict[str, LoadedBehavior] = {}
    failures = 0
    for name in library.files():
        try:
            loaded_files[name] = loaded = loader.load(name)
        except BehaviorFileError as error:
            failures += 1
            print("\n".join(str(problem) for problem in error.problems))
            continue
        referenced.update(loaded.files[1:])
        used_types.update(node.json_type for node in loaded.root.walk())
    for name, loaded in loaded_files.items():
        if name in referenced:
            continue  # shown inside the behavior that references it
        tree = BehaviorTree(loaded.root)
        size = payload_round_trip(tree)
        print(
            f"\n== {name}: {len(tree)} nodes, {len(tree.leaves())} leaves, "
            f"{len(loaded.files)} file(s), {size / 1000:.1f} kB of node payloads over LCM"
        )
        if loaded.root.notes:
            print(f"   {loaded.root.notes}")
        print("\n".join(outline(loaded.root, details=False)))
        if args.plans:
            print("leaf plan:")
            print("\n".join(leaf_plan(loaded)))
    unused = [row.json_type for row in NODE_TYPES if row.json_type not in used_types]
    print(
        f"\n{len(loaded_files)} of {len(library.files())} library files valid; "
        f"{len(used_types)} of {len(NODE_TYPES)} node types used"
        + (f"; unused: {', '.join(unused)}" if unused else "")
    )
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
