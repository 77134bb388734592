"""The node type registry."""

from __future__ import annotations

from behaviors.registry.node_registry import (
    NODE_TYPES,
    by_json_type,
    by_type_byte,
    node_types,
    unknown_type_message,
)
from behaviors.registry.node_type import NodeType

__all__ = [
    "NODE_TYPES",
    "NodeType",
    "by_json_type",
    "by_type_byte",
    "node_types",
    "unknown_type_message",
]
