"""Fallback: one concurrent try group, then a catch sequence that runs only if the try fails."""

from __future__ import annotations

from behaviors.nodes.base.node_definition import NodeDefinition


class FallbackNodeDefinition(NodeDefinition):
    """Fallback: one concurrent try group, then a catch sequence that runs only if the try fails."""

    json_type = "FallbackNodeDefinition"
    wire_type_byte = 2
    stem = "fallback_node"
