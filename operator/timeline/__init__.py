"""The timeline of a recorded run: the robot's tree, state and camera at any time of a log."""
