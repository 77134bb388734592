"""The demo: the behavior stack running behaviors on a robot, start to finish."""

from __future__ import annotations

from robot.demo.behavior_demo import DemoRun, run_behavior
from robot.demo.dynamic_session import DynamicSession
from robot.demo.kinematic_session import KinematicSession
from robot.demo.robot_session import RobotSession

__all__ = ["DemoRun", "DynamicSession", "KinematicSession", "RobotSession", "run_behavior"]
