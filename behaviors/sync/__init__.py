"""Replication of the behavior tree between the robot and operator apps."""
