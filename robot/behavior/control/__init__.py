"""Executors of the control node types."""
