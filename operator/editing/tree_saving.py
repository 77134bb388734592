"""Save the replica's tree to the library: its own file, and each referenced subtree to its own."""

from __future__ import annotations

from pathlib import Path

from operator_ui.editing.tree_editor import copy_subtree

from behaviors.errors import BehaviorTreeError
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_file_saver import save_tree
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError, LoadProblem
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.sync.tree_replica import TreeReplica

FILE_SUFFIX = ".json"


def file_references(root: NodeDefinition) -> NodeDefinition:
    """A copy of a tree where every subtree root named by a library path refers to that file.

    A file's root is named by its library path (``door/RightPullDoor.json``), and a replica
    does not carry where a subtree was loaded from, so the name says it.
    """
    duplicate = copy_subtree(root)
    for node in duplicate.walk():
        named_by_file = node is not duplicate and str(node.name).endswith(FILE_SUFFIX)
        node.file_reference = str(node.name) if named_by_file else None
    return duplicate


def save_replica_tree(
    replica: TreeReplica, library: BehaviorLibrary, name: str | None = None
) -> tuple[list[Path], list[LoadProblem]]:
    """Write the tree atomically under its root's name (or ``name``, for *Save as*).

    Returns:
        The files whose content changed, and every problem found by loading the result back.
    """
    tree = replica.tree
    if tree is None:
        raise BehaviorTreeError("there is no tree to save yet: wait for the robot or load one")
    target = name or str(tree.root.name)
    if not target.endswith(FILE_SUFFIX):
        raise BehaviorTreeError(
            f"save name '{target}' must be a library path ending in {FILE_SUFFIX}, "
            "e.g. door/MyDoor.json"
        )
    root = file_references(tree.root.definition)
    root.fields["name"].value = target
    changed = save_tree(root, library.root / target, library)
    try:
        problems = BehaviorFileLoader(library).load(target).warnings
    except BehaviorFileError as error:
        problems = error.problems
    return changed, problems
