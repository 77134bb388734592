"""Every node type: one definition and one runtime state file each, sharing a stem."""
