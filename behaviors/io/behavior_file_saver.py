"""Save definition trees as behavior files: canonical text, subtrees to their own files, atomic."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

from behaviors.io import json_style
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.nodes.base.node_definition import NodeDefinition


def definition_to_json(definition: NodeDefinition) -> dict[str, Any]:
    """The JSON object of one node: structure keys, then fields in declaration order.

    Children loaded from a file reference are written as ``{"file": ...}``.
    """
    raw: dict[str, Any] = {"type": definition.json_type}
    for spec in definition.specs:
        if spec.json_name == "notes":
            raw["notes"] = spec.value_type.to_json(definition.notes)
            raw["children"] = [
                {"file": child.file_reference}
                if child.file_reference
                else definition_to_json(child)
                for child in definition.children
            ]
        else:
            raw[spec.json_name] = spec.value_type.to_json(definition.fields[spec.json_name].value)
    return raw


def render_files(root: NodeDefinition, path: Path, library: BehaviorLibrary) -> dict[Path, str]:
    """The text of every file a tree saves to: its own, and one per referenced subtree."""
    files = {path: json_style.dumps(definition_to_json(root))}
    for node in root.walk():
        if node is not root and node.file_reference:
            files.update(render_files(node, library.root / node.file_reference, library))
    return files


def write_atomically(path: Path, text: str) -> None:
    """Replace a file's content all at once: a crash leaves the old file or the new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def save_tree(root: NodeDefinition, path: Path, library: BehaviorLibrary) -> list[Path]:
    """Write a tree and its referenced subtrees; return the files whose content changed.

    All texts are rendered before anything is written, so a failure leaves every file as it was.
    """
    changed = []
    for target, text in render_files(root, path, library).items():
        if not target.is_file() or target.read_text(encoding="utf-8") != text:
            write_atomically(target, text)
            changed.append(target)
    return changed
