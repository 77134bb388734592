"""Which windows sit in the viewport's dock space, read from Dear PyGui's layout text."""

from __future__ import annotations

import re

WINDOW = re.compile(r"^\[Window\]\[###(\d+)\]$")
DOCK_ID = re.compile(r"^DockId=(0x[0-9A-Fa-f]+)")
NODE = re.compile(r"^\s*(DockSpace|DockNode)\s+ID=(0x[0-9A-Fa-f]+)(?:.*\sParent=(0x[0-9A-Fa-f]+))?")


def docked_windows(layout: str) -> set[int]:
    """The integer tags of the windows docked in a dock space (not floating, not in a floating
    dock node of their own), from an ImGui init file's text."""
    window_nodes: dict[int, str] = {}
    parents: dict[str, str | None] = {}
    spaces: set[str] = set()
    window: int | None = None
    for line in layout.splitlines():
        if match := WINDOW.match(line):
            window = int(match.group(1))
        elif line.startswith("["):
            window = None
        elif window is not None and (match := DOCK_ID.match(line)):
            window_nodes[window] = match.group(1).lower()
        elif match := NODE.match(line):
            kind, node, parent = match.groups()
            parents[node.lower()] = parent.lower() if parent else None
            if kind == "DockSpace":
                spaces.add(node.lower())

    def root(node: str) -> str:
        seen = set()
        while parents.get(node) is not None and node not in seen:
            seen.add(node)
            node = parents[node]  # type: ignore[assignment]
        return node

    return {tag for tag, node in window_nodes.items() if node in parents and root(node) in spaces}
