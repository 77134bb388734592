"""Tree rows: visible rows follow collapsing; each leaf's status is drawn from the robot's."""

from __future__ import annotations

from operator_ui.panels.tree_rows import progress, row_label, row_status, visible_rows

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.tree.behavior_tree import BehaviorTree


def tree() -> BehaviorTree:
    root = ActionSequenceDefinition(name="root")
    group = ActionSequenceDefinition(name="group")
    group.children = [WaitActionDefinition(name="w1"), WaitActionDefinition(name="w2")]
    root.children = [group, WaitActionDefinition(name="w3")]
    return BehaviorTree(root, ReplicaRole.ROBOT)


def test_collapsed_rows_hide_their_children() -> None:
    behavior = tree()
    group = behavior.find("/group")
    assert [row.depth for row in visible_rows(behavior, set())] == [0, 1, 2, 2, 1]
    assert [row.node_id for row in visible_rows(behavior, {group.id})] == [
        behavior.root.id,
        group.id,
        behavior.find("/w3").id,
    ]


def test_each_status_is_drawn_distinctly() -> None:
    behavior = tree()
    w1, w2, w3 = (behavior.find(path) for path in ("/group/w1", "/group/w2", "/w3"))
    w1.has_failed = True
    w2.is_executing = True
    w2.nominal_execution_duration, w2.elapsed_execution_time = 2.0, 0.5
    w3.is_next_for_execution = True
    assert row_status(w1, 0, 1) == "failed"
    assert row_status(w2, 1, 1) == "executing"
    assert row_status(w3, 2, 2) == "next"
    w1.has_failed = False
    assert row_status(w1, 0, 2) == "succeeded"
    w3.is_next_for_execution = False
    assert row_status(w3, 2, 0) == "pending"
    assert row_status(behavior.root, None, 0) == "control"
    w3.is_active = False
    assert row_status(w3, 2, 0) == "inactive"
    assert progress(w2) == 0.25
    assert progress(w3) is None
    assert row_label(w2, unsaved=True) == "WaitAction  w2 *"
