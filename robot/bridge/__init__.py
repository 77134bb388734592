"""The operator link bridge: what crosses between the robot's network and the operators'."""

from __future__ import annotations

from robot.bridge.operator_bridge import OperatorBridge

__all__ = ["OperatorBridge"]
