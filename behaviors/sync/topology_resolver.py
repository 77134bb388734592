"""Turn replicated node locations into one tree, the same on every replica."""

from __future__ import annotations

from collections.abc import Mapping

from behaviors.sync.node_location import NodeLocation


def resolve_topology(
    root_id: int, locations: Mapping[int, NodeLocation], known: set[int] | frozenset[int]
) -> dict[int, list[int]]:
    """The tree the locations describe: parent id -> child ids, for every node in it.

    Every node names its parent, so no node can be in two places. Two moves that race can still
    close a cycle (X moved under Y while Y moved under X). As in the tree-move CRDT of Kleppmann
    et al. (2021), the later move loses: in each cycle the node whose location was written last
    goes back to its previous parent (or, when that does not lead to the root either, to the end
    of the root). A node whose ancestors lead to a deleted or unknown node is not in the tree.
    Siblings are ordered by position, then id. Only ``known`` nodes are placed.

    Args:
        root_id: the root node; if it is not known the tree is empty.
        locations: node id -> its location register.
        known: ids of nodes that exist on this replica.
    """
    if root_id not in known:
        return {}
    parent_of: dict[int, int] = {}
    for node_id in known:
        location = locations.get(node_id)
        if node_id != root_id and location is not None and location.parent_id in known:
            parent_of[node_id] = location.parent_id
    rescued: list[int] = []
    for _ in range(len(parent_of) + 1):
        cycle = _first_cycle(parent_of, root_id)
        if not cycle:
            break
        loser = max(cycle, key=lambda node_id: (locations[node_id].modified, node_id))
        previous = locations[loser].previous_parent_id
        del parent_of[loser]
        if previous in known and not _leads_to(previous, loser, parent_of, root_id):
            parent_of[loser] = previous
        else:
            parent_of[loser] = root_id
            rescued.append(loser)
    children_of: dict[int, list[int]] = {root_id: []}
    reachable = {root_id}
    by_parent: dict[int, list[int]] = {}
    for node_id, parent in parent_of.items():
        by_parent.setdefault(parent, []).append(node_id)
    frontier = [root_id]
    while frontier:
        parent = frontier.pop()
        children = sorted(
            by_parent.get(parent, []),
            key=lambda node_id: (
                node_id in rescued,
                _position(locations, node_id, parent),
                node_id,
            ),
        )
        children_of[parent] = children
        for child in children:
            if child not in reachable:
                reachable.add(child)
                children_of[child] = []
                frontier.append(child)
    return children_of


def _position(locations: Mapping[int, NodeLocation], node_id: int, parent: int) -> float:
    location = locations[node_id]
    if location.parent_id == parent:
        return location.position
    return location.previous_position  # placed back where a losing move took it from


def _leads_to(start: int, target: int, parent_of: Mapping[int, int], root_id: int) -> bool:
    """Whether following parents from ``start`` meets ``target`` (or loops) before the root."""
    seen = set()
    node = start
    while node != root_id:
        if node == target or node in seen:
            return True
        seen.add(node)
        if node not in parent_of:
            return False
        node = parent_of[node]
    return False


def _first_cycle(parent_of: Mapping[int, int], root_id: int) -> list[int]:
    """The nodes of one parent cycle (in a deterministic order), or an empty list."""
    state: dict[int, int] = {}  # 1: on the current path, 2: done
    for start in sorted(parent_of):
        path = []
        node = start
        while node in parent_of and node != root_id and node not in state:
            state[node] = 1
            path.append(node)
            node = parent_of[node]
        if state.get(node) == 1:
            return path[path.index(node) :]
        for visited in path:
            state[visited] = 2
    return []
