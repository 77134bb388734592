"""Text views of a replica's tree with status, and of what changed between two views."""

from __future__ import annotations

import json
from typing import Any

from behaviors.cli.outline import short_type
from behaviors.fields.field_holder import FieldHolder
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica

NodeView = tuple[str, dict[str, Any], dict[str, Any]]


def status_flags(state: NodeState) -> str:
    """``next``, ``executing``, ``failed`` and progress of a leaf; empty for others."""
    if not isinstance(state, ActionNodeState):
        return ""
    flags = [
        flag
        for flag, on in (
            ("next", state.is_next_for_execution),
            ("executing", state.is_executing),
            ("failed", state.has_failed),
        )
        if on
    ]
    if state.nominal_execution_duration:
        flags.append(f"{state.elapsed_execution_time:.1f}/{state.nominal_execution_duration:.1f} s")
    return "  " + " ".join(f"[{flag}]" for flag in flags) if flags else ""


def tree_lines(replica: TreeReplica) -> list[str]:
    """The tree as an outline with each node's status, then the execution fields."""
    tree = replica.tree
    if tree is None:
        return ["(no tree)"]
    lines = [f"{tree.root.name}  [{short_type(tree.root.definition)}]{status_flags(tree.root)}"]

    def draw(state: NodeState, prefix: str) -> None:
        for index, child in enumerate(state.children):
            last = index == len(state.children) - 1
            lines.append(
                f"{prefix}{'└── ' if last else '├── '}{child.name}  "
                f"[{short_type(child.definition)}]{status_flags(child)}"
            )
            draw(child, prefix + ("    " if last else "│   "))

    draw(tree.root, "")
    control = ", ".join(
        f"{name} {json.dumps(value)}" for name, value in replica.control.values().items()
    )
    lines.append(f"execution: {control}")
    return lines


def node_lines(replica: TreeReplica, path: str) -> list[str]:
    """One node as the replica holds it: path and type, each field, then each status value."""
    tree = replica.tree
    if tree is None:
        return ["(no tree)"]
    state = tree.find(path)
    lines = [f"{tree.path_of(state)}  [{state.definition.json_type}]  id {state.id:x}"]
    lines += [f"  {name} = {json.dumps(value)}" for name, value in _json(state.definition).items()]
    lines.append("status:")
    lines += [f"  {name} = {json.dumps(value)}" for name, value in _json(state).items()]
    return lines


def scene_lines(scene: SceneReplica) -> list[str]:
    """One line per scene object: type, pose, acceptance, and whether the operator froze it."""
    if not scene.objects:
        return ["scene: (empty)"]
    lines = ["scene:"]
    for name, item in sorted(scene.objects.items()):
        pose = item.pose
        lines.append(
            f"  {name}  [{item.object_type}] in {item.parent_frame_name} at "
            f"({pose['x']:.3f}, {pose['y']:.3f}, {pose['z']:.3f}) "
            f"yaw {pose['yawInDegrees']:.1f} deg"
            f"{'  established' if item.is_established else ''}"
            f"{'  frozen' if item.frozen else ''}"
        )
    return lines


def view(replica: TreeReplica) -> dict[int, NodeView]:
    """Node id -> (path, definition values, status values), values as in files."""
    tree = replica.tree
    if tree is None:
        return {}
    return {
        state.id: (tree.path_of(state), _json(state.definition), _json(state)) for state in tree
    }


def _json(holder: FieldHolder) -> dict[str, Any]:
    return {
        spec.json_name: spec.value_type.to_json(holder.fields[spec.json_name].value)
        for spec in holder.specs
    }


def changes(before: dict[int, NodeView], after: dict[int, NodeView]) -> list[str]:
    """One line per node added, removed or moved, and per field or status that changed."""
    lines = []
    for node_id in before.keys() - after.keys():
        lines.append(f"removed {before[node_id][0]}")
    for node_id, (path, definition, status) in after.items():
        old = before.get(node_id)
        if old is None:
            lines.append(f"added {path}")
            continue
        if old[0] != path:
            lines.append(f"moved {old[0]} -> {path}")
        for kind, new_values, old_values in (("", definition, old[1]), ("status ", status, old[2])):
            for name, value in new_values.items():
                if old_values.get(name) != value:
                    lines.append(
                        f"{path}: {kind}{name} {json.dumps(old_values.get(name))} -> "
                        f"{json.dumps(value)}"
                    )
    return lines
