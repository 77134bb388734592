"""The shared behavior layer: node definitions and states, fields, tree, registry, and files."""
