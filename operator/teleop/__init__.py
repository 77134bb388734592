"""Keyboard teleoperation: walking a few footsteps at a time toward the pressed direction."""
