"""Node types: motion."""
