"""Runtime state of the AI2RNode node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.ai2r_node_definition import AI2RNodeDefinition
from behaviors.values.scalar_types import Integer, Text


class AI2RNodeState(NodeState[AI2RNodeDefinition]):
    """Runtime state of an AI2R node: the reasoning module's last request; written by the robot."""

    definition_type = AI2RNodeDefinition

    last_goto_request = StatusSpec(
        "lastGotoRequest", Text(), "", "the node the reasoning module last asked to go to"
    )
    goto_request_count = StatusSpec(
        "gotoRequestCount", Integer(minimum=0), 0, "goto requests accepted so far"
    )
