"""Operator-side edits of the replica: tree operations, undo and redo, saving, pending edits."""
