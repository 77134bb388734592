"""The node inspector's parts: the shared field editor, the widget base, the widget table."""
