"""The behavior executor process: the robot replica of the tree, its executors and scene."""
