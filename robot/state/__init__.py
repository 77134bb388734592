"""Robot state on the robot host: forward kinematics into the named robot frames."""

from __future__ import annotations

from robot.state.robot_frames import ROBOT_FRAME_NAMES, RobotFrames, from_state_message

__all__ = ["ROBOT_FRAME_NAMES", "RobotFrames", "from_state_message"]
