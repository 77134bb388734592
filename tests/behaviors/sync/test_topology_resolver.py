"""Tests of resolve_topology: node location registers in, one tree out, the same everywhere."""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from behaviors.fields.last_modified import LastModified
from behaviors.sync.node_location import DELETED, NO_PARENT, NodeLocation
from behaviors.sync.topology_resolver import resolve_topology

ROOT = 1


def record(number: int = 1, timestamp_s: float = 0.0, writer_id: int = 7) -> LastModified:
    return LastModified(number, timestamp_s, writer_id)


def at(
    parent_id: int,
    position: float = 0.0,
    number: int = 1,
    timestamp_s: float = 0.0,
    writer_id: int = 7,
    previous: tuple[int, float] = (NO_PARENT, 0.0),
) -> NodeLocation:
    return NodeLocation(
        parent_id, position, record(number, timestamp_s, writer_id), previous[0], previous[1]
    )


def parents(tree: dict[int, list[int]]) -> dict[int, int]:
    return {child: parent for parent, children in tree.items() for child in children}


def assert_is_tree(tree: dict[int, list[int]], root_id: int, known: set[int]) -> None:
    """Every node has one parent (the root none), every node is reachable, no node repeats."""
    if not tree:
        return
    assert root_id in tree
    assert set(tree) <= known
    placed = [child for children in tree.values() for child in children]
    assert len(placed) == len(set(placed)), f"a node is placed twice: {tree}"
    assert root_id not in placed
    assert set(placed) | {root_id} == set(tree), f"children and nodes differ: {tree}"
    reached, stack = [], [root_id]
    while stack:
        node = stack.pop()
        reached.append(node)
        stack.extend(tree[node])
    assert sorted(reached) == sorted(tree), f"unreachable nodes or a cycle: {tree}"


def test_plain_tree_is_ordered_by_position() -> None:
    locations = {
        1: at(NO_PARENT),
        2: at(1, 0.0),
        3: at(1, 1.0),
        4: at(2, 5.0),
        5: at(2, -1.0),
    }

    tree = resolve_topology(ROOT, locations, {1, 2, 3, 4, 5})

    assert tree == {1: [2, 3], 2: [5, 4], 3: [], 4: [], 5: []}


def test_equal_positions_are_ordered_by_id() -> None:
    locations = {1: at(NO_PARENT), 9: at(1, 2.0), 3: at(1, 2.0), 5: at(1, 2.0)}

    assert resolve_topology(ROOT, locations, {1, 3, 5, 9}) == {1: [3, 5, 9], 3: [], 5: [], 9: []}


def test_unknown_root_gives_an_empty_tree() -> None:
    assert resolve_topology(ROOT, {2: at(1)}, {2}) == {}


def test_root_alone_is_a_tree() -> None:
    assert resolve_topology(ROOT, {}, {1, 2}) == {1: []}  # 2 was never located


def test_of_two_locations_of_one_node_the_newer_one_wins() -> None:
    # 4 moved from 2 to 3 on one replica while the older location came back from another
    older, newer = at(2, number=1), at(3, number=2)
    merged = older.merge(newer)
    assert merged == newer and newer.merge(older) == newer
    locations = {1: at(NO_PARENT), 2: at(1, 0.0), 3: at(1, 1.0), 4: merged}

    tree = resolve_topology(ROOT, locations, {1, 2, 3, 4})

    assert tree == {1: [2, 3], 2: [], 3: [4], 4: []}


def test_equal_numbers_are_settled_by_timestamp_then_writer() -> None:
    earlier, later = at(2, timestamp_s=4.0, writer_id=9), at(3, timestamp_s=5.0, writer_id=8)
    low_writer, high_writer = at(2, writer_id=8), at(3, writer_id=9)

    assert earlier.merge(later) == later.merge(earlier) == later
    assert low_writer.merge(high_writer) == high_writer.merge(low_writer) == high_writer


def test_mutual_moves_keep_both_nodes_and_undo_the_later_move() -> None:
    # 2 and 3 under the root; one replica moved 3 under 2 (written first), another moved 2
    # under 3 (written later): the later move goes back to where it came from
    locations = {
        1: at(NO_PARENT),
        2: at(3, 0.0, number=2, timestamp_s=6.0, previous=(1, 0.0)),
        3: at(2, 0.0, number=2, timestamp_s=5.0, previous=(1, 1.0)),
    }

    tree = resolve_topology(ROOT, locations, {1, 2, 3})

    assert_is_tree(tree, ROOT, {1, 2, 3})
    assert tree == {1: [2], 2: [3], 3: []}


def test_mutual_moves_under_different_parents_keep_both_subtrees() -> None:
    # root ─ A ─ X ─ x1 and root ─ B ─ Y; X moved under Y while Y moved under X
    a, b, x, y, x1 = 2, 3, 4, 5, 6
    locations = {
        1: at(NO_PARENT),
        a: at(1, 0.0),
        b: at(1, 1.0),
        x: at(y, 0.0, number=2, timestamp_s=3.0, writer_id=10, previous=(a, 0.0)),
        y: at(x, 0.0, number=2, timestamp_s=3.0, writer_id=20, previous=(b, 0.0)),
        x1: at(x, 0.0),
    }

    tree = resolve_topology(ROOT, locations, {1, a, b, x, y, x1})

    assert_is_tree(tree, ROOT, {1, a, b, x, y, x1})
    assert set(tree) == {1, a, b, x, y, x1}
    assert parents(tree)[y] == b  # writer 20 wrote last: its move of Y is undone
    assert parents(tree)[x] == y


def test_three_node_cycle_is_broken_once() -> None:
    locations = {
        1: at(NO_PARENT),
        2: at(4, number=3, previous=(1, 0.0)),
        3: at(2, number=2, previous=(1, 1.0)),
        4: at(3, number=5, previous=(1, 2.0)),
    }

    tree = resolve_topology(ROOT, locations, {1, 2, 3, 4})

    assert tree == {1: [4], 4: [2], 2: [3], 3: []}  # 4 wrote last: back under the root


def test_cycle_whose_previous_parent_is_gone_is_rescued_under_the_root() -> None:
    locations = {
        1: at(NO_PARENT),
        2: at(3, number=4, previous=(9, 0.0)),  # 9 no longer exists
        3: at(2, number=2, previous=(9, 1.0)),
        4: at(1, 0.0),
    }

    tree = resolve_topology(ROOT, locations, {1, 2, 3, 4})

    assert_is_tree(tree, ROOT, {1, 2, 3, 4})
    assert tree[1] == [4, 2]  # rescued nodes go to the end of the root
    assert tree[2] == [3]


def test_node_whose_parent_is_unknown_vanishes_with_its_subtree() -> None:
    locations = {1: at(NO_PARENT), 2: at(1), 3: at(9), 5: at(3)}

    tree = resolve_topology(ROOT, locations, {1, 2, 3, 5})  # 9 was deleted here

    assert tree == {1: [2], 2: []}


def test_node_whose_parent_is_deleted_vanishes() -> None:
    locations = {1: at(NO_PARENT), 2: at(1), 3: at(DELETED), 4: at(3)}

    assert resolve_topology(ROOT, locations, {1, 2, 3, 4}) == {1: [2], 2: []}


def test_unknown_nodes_are_left_out() -> None:
    locations = {1: at(NO_PARENT), 2: at(1, 0.0), 3: at(1, 1.0)}

    assert resolve_topology(ROOT, locations, {1, 2}) == {1: [2], 2: []}


def test_root_never_becomes_a_child() -> None:
    # the root's register names a parent (it was a child before a root replacement)
    locations = {1: at(2, number=9), 2: at(1), 3: at(2)}

    tree = resolve_topology(ROOT, locations, {1, 2, 3})

    assert tree == {1: [2], 2: [3], 3: []}


def test_self_parent_is_not_a_child_of_itself() -> None:
    locations = {1: at(NO_PARENT), 2: at(2, number=3, previous=(1, 0.0))}

    tree = resolve_topology(ROOT, locations, {1, 2})

    assert_is_tree(tree, ROOT, {1, 2})
    assert tree == {1: [2], 2: []}


def test_result_does_not_depend_on_insertion_order() -> None:
    locations = {
        1: at(NO_PARENT),
        2: at(1, 0.0),
        3: at(4, 1.0, number=3, previous=(1, 1.0)),
        4: at(3, 2.0, number=4, previous=(1, 2.0)),
        5: at(2, 0.0),
        6: at(2, 0.0),
        7: at(8, 0.0),
    }
    known = {1, 2, 3, 4, 5, 6, 7}
    expected = resolve_topology(ROOT, locations, known)
    rng = random.Random(3)
    for _ in range(50):
        items = list(locations.items())
        rng.shuffle(items)
        shuffled_known = list(known)
        rng.shuffle(shuffled_known)
        assert resolve_topology(ROOT, dict(items), set(shuffled_known)) == expected
    assert_is_tree(expected, ROOT, known)


NODES = list(range(1, 13))
locations_strategy = st.dictionaries(
    st.sampled_from(NODES),
    st.builds(
        NodeLocation,
        st.sampled_from([*NODES, NO_PARENT, DELETED, 99]),
        st.sampled_from([0.0, 1.0, 1.5, -2.0]),
        st.builds(
            LastModified,
            st.integers(0, 4),
            st.sampled_from([0.0, 1.0, 2.5, -3.0]),
            st.integers(1, 3),
        ),
        st.sampled_from([*NODES, NO_PARENT, DELETED, 99]),
        st.sampled_from([0.0, 1.0, 0.5]),
    ),
    max_size=len(NODES),
)


@settings(max_examples=400, deadline=None)
@given(
    locations=locations_strategy,
    root_id=st.sampled_from(NODES),
    known=st.sets(st.sampled_from(NODES), min_size=1),
    shuffle_seed=st.integers(0, 2**32 - 1),
)
def test_random_locations_always_resolve_to_one_tree_independent_of_order(
    locations: dict[int, NodeLocation], root_id: int, known: set[int], shuffle_seed: int
) -> None:
    tree = resolve_topology(root_id, locations, known)

    assert_is_tree(tree, root_id, known)
    assert (root_id in tree) == (root_id in known)
    placed = parents(tree)
    for node_id, parent in placed.items():
        location = locations[node_id]
        # a node sits where its register says, where its last move came from, or (rescued from
        # a cycle) under the root
        assert parent in (location.parent_id, location.previous_parent_id, root_id)
    for node_id, location in locations.items():
        # a node whose parent is placed and that no cycle involves is placed under it
        if (
            node_id in known
            and node_id != root_id
            and location.parent_id in tree
            and location.parent_id != node_id
        ):
            assert node_id in tree, f"{node_id} under placed {location.parent_id}: {tree}"
    rng = random.Random(shuffle_seed)
    items = list(locations.items())
    rng.shuffle(items)
    known_order = list(known)
    rng.shuffle(known_order)
    assert resolve_topology(root_id, dict(items), set(known_order)) == tree
    assert resolve_topology(root_id, locations, frozenset(known)) == tree


@settings(max_examples=200, deadline=None)
@given(
    parent_choices=st.lists(st.integers(0, 11), min_size=11, max_size=11),
    positions=st.lists(st.sampled_from([0.0, 1.0, 2.0, 0.5]), min_size=11, max_size=11),
)
def test_acyclic_locations_give_exactly_the_nodes_that_reach_the_root(
    parent_choices: list[int], positions: list[float]
) -> None:
    # node k (2..12) names a parent among 1..k-1 or an unknown node: no cycle is possible
    locations = {1: at(NO_PARENT)}
    for node_id, (choice, position) in enumerate(zip(parent_choices, positions), start=2):
        parent = choice % node_id if choice else 50  # 0 (and choice 0) -> unknown parent
        locations[node_id] = at(parent or 50, position)
    known = set(locations)

    tree = resolve_topology(ROOT, locations, known)

    reaching = {1}
    for node_id in range(2, 13):  # parents have lower ids, so one pass decides
        if locations[node_id].parent_id in reaching:
            reaching.add(node_id)
    assert set(tree) == reaching
    for node_id in reaching - {1}:
        assert parents(tree)[node_id] == locations[node_id].parent_id
    for children in tree.values():
        keys = [(locations[child].position, child) for child in children]
        assert keys == sorted(keys)
