"""Node types: scene."""
