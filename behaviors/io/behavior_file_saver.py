"""Save definition trees as behavior files: canonical text, subtrees to their own files, atomic."""

from __future__ import annotations

import os
import stat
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


def _stage(path: Path, text: str) -> str:
    """Write ``text`` to a temporary file beside ``path`` with the mode ``path`` has (or would)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, _mode_for(path))
    except BaseException:
        os.unlink(temporary)
        raise
    return temporary


def _mode_for(path: Path) -> int:
    if path.exists():
        return stat.S_IMODE(path.stat().st_mode)
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def write_atomically(path: Path, text: str) -> None:
    """Replace a file's content all at once: a crash leaves the old file or the new one."""
    temporary = _stage(path, text)
    try:
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def save_tree(root: NodeDefinition, path: Path, library: BehaviorLibrary) -> list[Path]:
    """Write a tree and its referenced subtrees; return the files whose content changed.

    Every text is rendered and written to a temporary file before any file is replaced, so a
    failure while preparing leaves every file as it was; each replacement itself is atomic.
    """
    staged: list[tuple[str, Path]] = []
    try:
        for target, text in render_files(root, path, library).items():
            if not target.is_file() or target.read_text(encoding="utf-8") != text:
                staged.append((_stage(target, text), target))
        for temporary, target in staged:
            os.replace(temporary, target)
    finally:
        for temporary, _ in staged:
            if os.path.exists(temporary):
                os.unlink(temporary)
    return [target for _, target in staged]
