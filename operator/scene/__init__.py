"""Inspector widgets of the scene node types."""
