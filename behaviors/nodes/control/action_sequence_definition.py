"""Action sequence: the passive grouping of a named routine."""

from __future__ import annotations

from behaviors.nodes.base.node_definition import NodeDefinition


class ActionSequenceDefinition(NodeDefinition):
    """Action sequence: the passive grouping of a named routine."""

    json_type = "ActionSequenceDefinition"
    wire_type_byte = 1
    stem = "action_sequence"
