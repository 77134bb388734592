"""Replicated field kinds and their metadata."""
