"""Text views of definition trees: a file-browser outline and one-line field summaries."""

from __future__ import annotations

import json

from behaviors.nodes.base.action_node_definition import PREVIOUS, ActionNodeDefinition
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.values.record import Record, RecordList
from behaviors.values.scalar_types import Number

BASE_FIELDS = {"name", "notes", "executeAfterAction"}


def short_type(definition: NodeDefinition) -> str:
    """``NeckActionDefinition`` -> ``NeckAction``."""
    return definition.json_type.removesuffix("Definition")


def summarize(definition: NodeDefinition) -> str:
    """The node's own fields that differ from their defaults, with units."""
    parts = []
    for spec in definition.specs:
        value_type, value = spec.value_type, definition.fields[spec.json_name].value
        if spec.json_name in BASE_FIELDS or value == spec.default:
            continue
        if isinstance(value_type, RecordList):
            parts.append(f"{spec.json_name} {len(value)} item{'s' if len(value) != 1 else ''}")
            continue
        raw = value_type.to_json(value)
        if isinstance(value_type, Record):
            defaults = value_type.to_json(value_type.default())
            raw = {key: item for key, item in raw.items() if item != defaults[key]}
        unit = f" {value_type.unit}" if isinstance(value_type, Number) and value_type.unit else ""
        parts.append(f"{spec.json_name} {json.dumps(raw, separators=(', ', ': '))}{unit}")
    return ", ".join(parts)


def outline(root: NodeDefinition, details: bool = True) -> list[str]:
    """Lines drawing the tree like a file browser, one node per line."""
    lines = [f"{root.name}  [{short_type(root)}]"]

    def draw(node: NodeDefinition, prefix: str) -> None:
        for index, child in enumerate(node.children):
            last = index == len(node.children) - 1
            label = f"{child.name}  [{short_type(child)}]"
            if child.file_reference:
                label += f"  (file {child.file_reference})"
            if isinstance(child, ActionNodeDefinition) and child.execute_after_action != PREVIOUS:
                label += f"  after: {child.execute_after_action}"
            summary = summarize(child) if details else ""
            lines.append(
                f"{prefix}{'└── ' if last else '├── '}{label}"
                + (f"  — {summary}" if summary else "")
            )
            draw(child, prefix + ("    " if last else "│   "))

    draw(root, "")
    return lines
