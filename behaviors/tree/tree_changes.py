"""What changed in a tree: topology edits, definition writes and status changes, as they happen."""

from __future__ import annotations


class TreeChanges:
    """Counters and per-watcher sets of changed nodes, so work can follow the change.

    The tree installs a hook on every node's state and definition (``FieldHolder.on_write``)
    that reports here; the executor compares the counters with what it last saw, and
    replication drains a watch set instead of visiting every node.

    Attributes:
        topology: counts topology edits (build, insert, remove, move, relayout).
        definitions: counts definition writes (local edits, stamps, and merges that won).
    """

    def __init__(self) -> None:
        self.topology = 0
        self.definitions = 0
        self._watchers: list[set[int]] = []

    def watch(self) -> set[int]:
        """A set that from now on collects the ids of nodes whose fields changed; the watcher
        empties it when it has looked."""
        changed: set[int] = set()
        self._watchers.append(changed)
        return changed

    def topology_changed(self) -> None:
        """A node was added, removed or moved."""
        self.topology += 1

    def definition_written(self, node_id: int) -> None:
        """A field of a node's definition was written."""
        self.definitions += 1
        for changed in self._watchers:
            changed.add(node_id)

    def status_written(self, node_id: int) -> None:
        """A robot-owned status field of a node took a new value."""
        for changed in self._watchers:
            changed.add(node_id)
