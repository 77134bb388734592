"""Controllers that turn robot state or sensors into joint commands."""
