"""Turn replicated child lists into one tree, the same on every replica."""

from __future__ import annotations

import heapq
from collections.abc import Mapping

from behaviors.fields.last_modified import LastModified
from behaviors.sync.child_claims import ChildClaims


def resolve_topology(
    root_id: int, claims: Mapping[int, ChildClaims], known: set[int] | frozenset[int]
) -> dict[int, list[int]]:
    """The tree the child lists describe: parent id -> child ids, for every node in it.

    Each child list is a last-writer-wins register, so after concurrent moves a node can be named
    by two lists, and concurrent moves can even name each other (a cycle). The rules, applied
    identically everywhere, give one tree:

    1. A node belongs to the list with the newest record that names it (ties: higher parent id).
    2. Nodes are placed outward from the root; a node whose winning list is not reachable from
       the root (a cycle, or a parent that was deleted) goes to its best list that is reachable,
       chosen in order of that list's record.
    3. A node no reachable list names is not in the tree (it was deleted, or its subtree was).

    Only ``known`` nodes (those the replica can build) are placed; the root is never a child.

    Args:
        root_id: the root node; if it is not known the tree is empty.
        claims: node id -> its child list register.
        known: ids of nodes that exist on this replica.
    """
    if root_id not in known:
        return {}
    claimants: dict[int, list[tuple[LastModified, int]]] = {}
    for parent, register in claims.items():
        if parent not in known:
            continue
        for child in set(register.children):
            if child != root_id and child != parent and child in known:
                claimants.setdefault(child, []).append((register.modified, parent))
    best = {child: max(entries) for child, entries in claimants.items()}
    parent_of: dict[int, int] = {}
    attached = {root_id}
    frontier = [root_id]
    # (negated priority) heap of children whose best reachable list is not their winning list
    fallback: list[tuple[tuple[int, float, int, int], int, int]] = []

    def attach_children_of(parent: int) -> None:
        for child in claims[parent].children if parent in claims else ():
            if child in attached or child not in best:
                continue
            if best[child][1] == parent:
                attached.add(child)
                parent_of[child] = parent
                frontier.append(child)
            else:
                record = claims[parent].modified
                key = (-record.number, -record.timestamp_s, -record.writer_id, -parent)
                heapq.heappush(fallback, (key, child, parent))

    while frontier or fallback:
        while frontier:
            attach_children_of(frontier.pop())
        while fallback:
            _, child, parent = heapq.heappop(fallback)
            if child not in attached:
                attached.add(child)
                parent_of[child] = parent
                frontier.append(child)
                break
    children_of: dict[int, list[int]] = {node: [] for node in attached}
    for parent in attached:
        seen: set[int] = set()
        for child in claims[parent].children if parent in claims else ():
            if parent_of.get(child) == parent and child not in seen:
                seen.add(child)
                children_of[parent].append(child)
    return children_of
