"""bin/launch: named sets of the stack's processes, started and supervised together."""
