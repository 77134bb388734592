"""Action sequence: the passive grouping of a named routine."""

from __future__ import annotations

from behaviors.nodes.base.node_definition import NodeDefinition


class ActionSequenceDefinition(NodeDefinition):
    """Action sequence: the passive grouping of a named routine."""

    json_type = "ActionSequenceDefinition"
    stem = "action_sequence"
