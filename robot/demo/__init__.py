"""The demo: the behavior stack running behaviors on a robot, start to finish."""
