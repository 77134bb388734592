"""The app's dockable panels, one per file; each draws from the replica and the inbox."""
