"""Exceptions of the behavior stack: one root, one subclass per area."""

from __future__ import annotations


class StackError(Exception):
    """Root of every error the stack raises on purpose."""


class BehaviorDefinitionError(StackError, ValueError):
    """A node definition or a field value is invalid."""


class OwnershipError(StackError):
    """A replica wrote a field its role does not own (e.g. an operator writing robot status)."""


class BehaviorTreeError(StackError, ValueError):
    """A tree operation would break the tree (cycle, unknown node, node in two places)."""
