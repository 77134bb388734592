"""Tests of how executeAfterAction and nodeToGoto name other nodes."""

from __future__ import annotations

from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.tree import NEXT, execute_after_candidates, resolve_execute_after, resolve_goto
from behaviors.tree.node_references import waited_leaf


def sequence(name: str, *children: NodeDefinition) -> NodeDefinition:
    definition = ActionSequenceDefinition(name=name)
    definition.children.extend(children)
    return definition


def wait(name: str, after: str = "Previous") -> NodeDefinition:
    return WaitActionDefinition(name=name, execute_after_action=after)


def build() -> tuple[NodeDefinition, dict[str, NodeDefinition]]:
    """root [Approach [head (after Approach), look], grip (after Approach), Empty [],
    settle (after head), pause (after Empty), begin (after Beginning)]"""
    head, look = wait("head", after="Approach"), wait("look")
    grip, settle = wait("grip", after="Approach"), wait("settle", after="head")
    empty = sequence("Empty")
    pause, begin = wait("pause", after="Empty"), wait("begin", after="Beginning")
    approach = sequence("Approach", head, look)
    root = sequence("root", approach, grip, empty, settle, pause, begin)
    return root, {node.name: node for node in root.walk()}  # type: ignore[misc]


def test_candidates_are_the_nodes_before_the_leaf_nearest_first() -> None:
    root, nodes = build()
    names = [node.name for node in execute_after_candidates(root, nodes["grip"])]
    assert names == ["look", "head", "Approach", "root"]


def test_a_name_resolves_to_an_ancestor() -> None:
    root, nodes = build()
    assert resolve_execute_after(root, nodes["head"]) is nodes["Approach"]


def test_a_name_resolves_to_a_preceding_node() -> None:
    root, nodes = build()
    assert resolve_execute_after(root, nodes["grip"]) is nodes["Approach"]
    assert resolve_execute_after(root, nodes["settle"]) is nodes["head"]


def test_the_nearest_of_two_equal_names_wins() -> None:
    early, late = wait("dup"), wait("dup")
    leaf = wait("leaf", after="dup")
    root = sequence("root", early, sequence("G", late), leaf)
    assert resolve_execute_after(root, leaf) is late


def test_a_name_only_after_the_leaf_does_not_resolve() -> None:
    later = wait("later")
    leaf = wait("leaf", after="later")
    root = sequence("root", leaf, later)
    assert resolve_execute_after(root, leaf) is None


def test_previous_is_the_leaf_before_in_depth_first_order() -> None:
    root, nodes = build()
    assert resolve_execute_after(root, nodes["look"]) is nodes["head"]
    x, y = wait("x"), wait("y")
    assert resolve_execute_after(sequence("root", sequence("G", x), y), y) is x


def test_previous_of_the_first_leaf_and_beginning_resolve_to_nothing() -> None:
    first = wait("first")
    root = sequence("root", first, wait("b", after="Beginning"))
    assert resolve_execute_after(root, first) is None
    assert resolve_execute_after(root, root.children[1]) is None


def test_goto_resolves_to_the_first_node_with_the_name_depth_first() -> None:
    first, second = wait("x"), wait("x")
    root = sequence("root", sequence("G", first), second)
    assert resolve_goto(root, "x") is first
    assert resolve_goto(root, "G") is root.children[0]
    assert resolve_goto(root, "missing") is None
    assert NEXT == "Next"


def test_a_leaf_named_leaf_is_waited_for_itself() -> None:
    root, nodes = build()
    assert waited_leaf(root, nodes["settle"]) is nodes["head"]


def test_a_named_ancestor_waits_for_the_last_leaf_before_it_begins() -> None:
    root, nodes = build()
    assert waited_leaf(root, nodes["head"]) is None  # nothing runs before Approach
    inner = wait("inner", after="G")
    root2 = sequence("root", wait("before"), sequence("G", wait("g1"), inner))
    assert waited_leaf(root2, inner) is root2.children[0]


def test_a_named_preceding_group_waits_for_its_last_leaf() -> None:
    root, nodes = build()
    assert waited_leaf(root, nodes["grip"]) is nodes["look"]


def test_a_named_group_without_leaves_waits_for_the_leaf_before_it() -> None:
    root, nodes = build()
    assert waited_leaf(root, nodes["pause"]) is nodes["grip"]


def test_beginning_waits_for_nothing_and_previous_for_the_previous_leaf() -> None:
    root, nodes = build()
    assert waited_leaf(root, nodes["begin"]) is None
    assert waited_leaf(root, nodes["look"]) is nodes["head"]
