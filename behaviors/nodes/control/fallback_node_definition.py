"""Fallback: one concurrent try group, then a catch sequence that runs only if the try fails."""

from __future__ import annotations

from behaviors.nodes.base.node_definition import NodeDefinition


class FallbackNodeDefinition(NodeDefinition):
    """Fallback: one concurrent try group, then a catch sequence that runs only if the try fails."""

    json_type = "FallbackNodeDefinition"
    stem = "fallback_node"
