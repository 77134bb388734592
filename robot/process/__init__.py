"""Pieces every robot-host process shares: clock and heartbeat."""
