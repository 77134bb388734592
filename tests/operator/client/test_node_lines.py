"""behavior-client show NODE_PATH: one node's fields and status as the replica holds them."""

from __future__ import annotations

import pytest
from operator_ui.client.tree_printer import node_lines

from behaviors.errors import BehaviorTreeError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.sync.tree_replica import TreeReplica


def test_a_node_prints_every_field_then_its_status() -> None:
    root = ActionSequenceDefinition(name="root")
    root.children = [NeckActionDefinition(name="Head up", pitch_in_degrees=17.5)]
    replica = TreeReplica(ReplicaRole.ROBOT)
    replica.replace_root(root)
    lines = node_lines(replica, "/Head up")
    assert lines[0].startswith("/Head up  [NeckActionDefinition]  id ")
    assert "  pitchInDegrees = 17.5" in lines
    assert lines.index("status:") > lines.index("  pitchInDegrees = 17.5")
    assert "  isNextForExecution = false" in lines
    with pytest.raises(BehaviorTreeError, match="children: 'Head up'"):
        node_lines(replica, "/Head down")
