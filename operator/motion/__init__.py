"""Inspector widgets of the motion node types."""
