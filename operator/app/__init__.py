"""The operator app: its process, frame loop, layout, snapshot, and the state panels share."""
