"""Executors of the scene and reasoning node types."""
