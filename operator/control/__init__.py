"""Inspector widgets of the control node types."""
