"""Executors of the motion node types."""
